target_sources(field PRIVATE BoundaryLinks.cpp LatticeBoltzmann.cpp Layout.cpp PopulationHalo.cpp Units.cpp)
