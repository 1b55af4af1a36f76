// The Spectral object: its life cycle and its raw transforms. The operators over the Fourier
// modes are in ModeOperators.cpp.
#include "spectral/Spectral.hpp"

#include "core/Loop.hpp"
#include "spectral/SpectralState.hpp"

namespace fieldkit {

Spectral::Spectral(const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm,
                   FftPlanner planner, std::filesystem::path wisdomFile)
    : state_(std::make_unique<detail::SpectralState>(
          slabs, comm, planner, comm.isParallel() ? mpiWisdomFile(wisdomFile) : wisdomFile)) {}

Spectral::Spectral(const Grid& grid, FftPlanner planner, std::filesystem::path wisdomFile)
    : Spectral(parallel::SlabDecomposition(grid, parallel::Communicator::serial()),
               parallel::Communicator::serial(), planner, std::move(wisdomFile)) {}

Spectral::~Spectral() = default;
Spectral::Spectral(Spectral&&) noexcept = default;
Spectral& Spectral::operator=(Spectral&&) noexcept = default;

const Grid& Spectral::grid() const { return state_->slabs.localGrid(); }
const parallel::SlabDecomposition& Spectral::slabs() const { return state_->slabs; }
const parallel::Communicator& Spectral::communicator() const { return state_->comm; }
int Spectral::threads() const { return state_->threads; }
std::int64_t Spectral::modeBufferSize() const { return state_->modeCount; }

void Spectral::forward(const Field<double>& f, int c, std::complex<double>* modes) {
    state_->check(f, f.components(), "f");
    state_->forward(f, c, modes);
}

void Spectral::inverse(std::complex<double>* modes, Field<double>& f, int c) {
    state_->check(f, f.components(), "f");
    state_->inverse(modes, f, c);
}

void Spectral::roundTripUnnormalised(const VectorField& in, VectorField& out) {
    auto& s = *state_;
    s.check(in, 3, "in");
    s.check(out, 3, "out");
    for (int c = 0; c < 3; ++c) s.forward(in, c, s.spec[c].get());
    for (int c = 0; c < 3; ++c) s.inverse(s.spec[c].get(), out, c);
}

void Spectral::forgetWisdom() {
    auto lock = fftw::plannerLock();
    fftw_forget_wisdom();
}

std::filesystem::path mpiWisdomFile(const std::filesystem::path& serialWisdomFile) {
    if (serialWisdomFile.empty()) return {};
    std::filesystem::path p = serialWisdomFile;
    p += ".mpi";
    return p;
}

void vorticityFromGradient(const GradientField& gradU, VectorField& omega) {
    const auto g = gradU.view();
    const auto w = omega.view();
    parallelFor(omega.interior(), [&](int i, int j, int k) {
        w(i, j, k, 0) = g(i, j, k, 7) - g(i, j, k, 5); // ∂w/∂y − ∂v/∂z
        w(i, j, k, 1) = g(i, j, k, 2) - g(i, j, k, 6); // ∂u/∂z − ∂w/∂x
        w(i, j, k, 2) = g(i, j, k, 3) - g(i, j, k, 1); // ∂v/∂x − ∂u/∂y
    });
}

} // namespace fieldkit
