target_sources(field PRIVATE Kernels.cpp SlabPlan.cpp Transfer.cpp ParticleToGrid.cpp
                             GridToParticle.cpp FaceTransfer.cpp Interpolation.cpp ParticleSort.cpp Seeding.cpp)
