#pragma once
// The spectral operators of Spectral on a z-slab decomposed grid, on FFTW-MPI's distributed
// real-to-complex transforms (METHODS §0, §3, §5, with the same conventions: k = 2π m / L,
// Nyquist modes of an even axis zeroed, Derivative::centralDifference for k' = sin(k dx)/dx).
// Each rank passes its slab Field (a Field on SlabDecomposition::localGrid(), any ghost width;
// ghosts untouched) and holds the Fourier modes of the same z-planes: the output is not
// transposed (FFTW_MPI_TRANSPOSED_OUT would save two all-to-alls per pair of transforms, kept
// for when it is measured). Results equal the serial Spectral's to round-off (a different FFT
// factorisation, not the same bits).
//
// Planned once in the constructor. Wisdom: rank 0 imports the wisdom file, FFTW-MPI broadcasts
// it to every rank before planning (so all ranks plan alike) and gathers it after, and rank 0
// writes the file when it changed. With the serial stand-in communicator every operator is the
// serial Spectral's (forward() and inverse() need a parallel run).
#include <complex>
#include <cstdint>
#include <filesystem>
#include <memory>

#include "core/Field.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit {

namespace detail {
struct DistributedState; // FFTW-MPI plans, buffers, wavenumber tables
}

class DistributedSpectral {
public:
    // Collective. std::invalid_argument for a grid that is not periodic on every axis; the
    // wisdom file's InputError (rank 0 reads it) is thrown on every rank.
    DistributedSpectral(const parallel::SlabDecomposition& slabs,
                        const parallel::Communicator& comm,
                        FftPlanner planner = FftPlanner::measure,
                        std::filesystem::path wisdomFile = {});
    ~DistributedSpectral();
    DistributedSpectral(const DistributedSpectral&) = delete;
    DistributedSpectral& operator=(const DistributedSpectral&) = delete;

    // All collective; fields are this rank's slab. Same meaning as the Spectral members.
    void project(VectorField& u, Derivative d = Derivative::spectral);
    void project(VectorField& u, ScalarField& pressure, double rho, double dt,
                 Derivative d = Derivative::spectral);
    void solvePoisson(const ScalarField& rhs, ScalarField& phi,
                      Derivative d = Derivative::spectral);
    void curl(const VectorField& u, VectorField& omega, Derivative d = Derivative::spectral);
    void velocityFromVorticity(const VectorField& omega, VectorField& u);
    void gradient(const ScalarField& phi, VectorField& grad, Derivative d = Derivative::spectral);
    void divergence(const VectorField& u, ScalarField& div, Derivative d = Derivative::spectral);
    // A scalar or vector field (one type, as in Spectral).
    void diffuse(Field<double>& f, double nu, double dt);

    // The size of a mode buffer for forward() and inverse(): the rank's Fourier modes
    // (local nz, ny, nx/2 + 1), x fastest, the slab's planes, and after them the scratch
    // FFTW-MPI's transposes need (fftw_mpi_local_size_3d's allocation).
    std::int64_t modeBufferSize() const;
    // Unnormalised r2c of component c of the slab into `modes`, and c2r back into component c
    // (overwrites `modes`): inverse(forward(f)) = N f.
    void forward(const Field<double>& f, int c, std::complex<double>* modes);
    void inverse(std::complex<double>* modes, Field<double>& f, int c);

private:
    parallel::SlabDecomposition slabs_;
    parallel::Communicator comm_;
    std::unique_ptr<Spectral> serial_;
    std::unique_ptr<detail::DistributedState> state_;
};

// The wisdom file of the parallel runs of a case: `<serial file>.mpi` (empty stays empty). FFTW's
// wisdom header signs the set of registered solvers, which fftw_mpi_init extends, so the
// serial and the MPI planners reject each other's wisdom: each kind of run keeps its own file.
std::filesystem::path mpiWisdomFile(const std::filesystem::path& serialWisdomFile);

} // namespace fieldkit
