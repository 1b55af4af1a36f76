target_sources(field PRIVATE)
