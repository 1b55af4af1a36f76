target_sources(field PRIVATE Fftw.cpp FftwMpi.cpp Spectral.cpp SpectralState.cpp Wavenumbers.cpp Wisdom.cpp)
# FFTW-MPI operators on z-slabs for runs on several ranks (issue 8).
target_sources(field PRIVATE DistributedSpectral.cpp)
