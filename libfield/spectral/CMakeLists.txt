target_sources(field PRIVATE Fftw.cpp FftwMpi.cpp ModeOperators.cpp Spectral.cpp SpectralState.cpp
                             Wavenumbers.cpp Wisdom.cpp)
