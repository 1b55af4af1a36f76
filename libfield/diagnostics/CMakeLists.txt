target_sources(field PRIVATE Diagnostics.cpp EnergyRate.cpp)
