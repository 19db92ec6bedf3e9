# tests of candidates, evaluation, FH and slamm discover
