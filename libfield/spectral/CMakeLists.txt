target_sources(field PRIVATE Derivatives.cpp Diffusion.cpp Fftw.cpp Projection.cpp Spectral.cpp
                             SpectralState.cpp Wavenumbers.cpp Wisdom.cpp)
