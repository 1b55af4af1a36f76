# The MPI layer (issue 8): communicator, slab decomposition along z, ghost-plane exchange.
target_sources(field PRIVATE Communicator.cpp Halo.cpp MpiSession.cpp SlabDecomposition.cpp
                             RankMain.cpp ParticleMigration.cpp
                             OnRoot.cpp Traffic.cpp LibraryMpi.cpp)
