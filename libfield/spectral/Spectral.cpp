// The Spectral object's life cycle; its operators live in Projection.cpp, Derivatives.cpp and
// Diffusion.cpp.
#include "spectral/Spectral.hpp"

#include "spectral/SpectralState.hpp"

namespace fieldkit {

Spectral::Spectral(const Grid& grid, FftPlanner planner, std::filesystem::path wisdomFile)
    : grid_(grid), state_(std::make_unique<detail::SpectralState>(grid, planner, wisdomFile)) {}

Spectral::~Spectral() = default;
Spectral::Spectral(Spectral&&) noexcept = default;
Spectral& Spectral::operator=(Spectral&&) noexcept = default;

int Spectral::threads() const { return state_->threads; }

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

} // namespace fieldkit
