# target_sources(slamm_discovery PRIVATE ...) of candidates, evaluation, FH, the CLI job
