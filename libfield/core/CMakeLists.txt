target_sources(field PRIVATE Error.cpp Grid.cpp ParticleSet.cpp)
