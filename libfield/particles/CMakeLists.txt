target_sources(field PRIVATE Kernels.cpp SlabPlan.cpp Transfer.cpp Interpolation.cpp
                             ParticleSort.cpp Seeding.cpp)
