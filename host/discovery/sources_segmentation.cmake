# target_sources(slamm_discovery PRIVATE ...) of the spectral superpixels and GBH
