target_sources(field PRIVATE Dictionary.cpp)
