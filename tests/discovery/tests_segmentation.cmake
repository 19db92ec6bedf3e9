# tests of the spectral superpixels and GBH
