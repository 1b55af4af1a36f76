target_sources(field PRIVATE Diagnostics.cpp DiagnosticsCsv.cpp EnergyRate.cpp)
