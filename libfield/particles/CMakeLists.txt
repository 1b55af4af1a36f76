target_sources(field PRIVATE Kernels.cpp SlabPlan.cpp Transfer.cpp ParticleToGrid.cpp
                             GridToParticle.cpp FaceTransfer.cpp Obstacles.cpp Interpolation.cpp ParticleSort.cpp Seeding.cpp)
