#include "core/ParticleSet.hpp"

#include <cmath>

namespace fieldkit {

void ParticleSet::enableAffine() {
    affine_ = true;
    for (auto& c : C) c.assign(size(), 0.0);
}

void ParticleSet::enableCirculation() {
    circulation_ = true;
    for (auto& a : alpha) a.assign(size(), 0.0);
}

void ParticleSet::resize(std::size_t n) {
    for (auto& a : x) a.resize(n);
    for (auto& a : v) a.resize(n);
    mass.resize(n);
    if (affine_)
        for (auto& a : C) a.resize(n);
    if (circulation_)
        for (auto& a : alpha) a.resize(n);
}

void ParticleSet::reserve(std::size_t n) {
    for (auto& a : x) a.reserve(n);
    for (auto& a : v) a.reserve(n);
    mass.reserve(n);
    if (affine_)
        for (auto& a : C) a.reserve(n);
    if (circulation_)
        for (auto& a : alpha) a.reserve(n);
}

void ParticleSet::push_back(const Vec3& position, const Vec3& velocity, double m) {
    for (int a = 0; a < 3; ++a) {
        x[a].push_back(position[a]);
        v[a].push_back(velocity[a]);
    }
    mass.push_back(m);
    if (affine_)
        for (auto& c : C) c.push_back(0.0);
    if (circulation_)
        for (auto& c : alpha) c.push_back(0.0);
}

Mat3 ParticleSet::affine(std::size_t p) const {
    Mat3 m = Mat3::Zero();
    if (!affine_) return m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m(r, c) = C[3 * r + c][p];
    return m;
}

void ParticleSet::setAffine(std::size_t p, const Mat3& m) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) C[3 * r + c][p] = m(r, c);
}

void ParticleSet::reflectAtWalls(const Grid& grid) {
    for (int a = 0; a < 3; ++a) {
        if (grid.periodic(a)) continue;
        const double lo = grid.origin()[a];
        const double hi = lo + grid.length()[a];
        const double top = std::nextafter(hi, lo); // positions lie in [lo, hi)
        double* xa = x[a].data();
        const std::size_t n = size();
#pragma omp parallel for schedule(static)
        for (std::size_t p = 0; p < n; ++p) {
            double s = xa[p];
            if (s >= lo && s < hi) continue;
            s = s < lo ? 2 * lo - s : 2 * hi - s;
            xa[p] = s < lo ? lo : s > top ? top : s;
        }
    }
}

void ParticleSet::wrapPeriodic(const Grid& grid) {
    for (int a = 0; a < 3; ++a) {
        if (!grid.periodic(a)) continue;
        const double lo = grid.origin()[a];
        const double len = grid.length()[a];
        double* xa = x[a].data();
        const std::size_t n = size();
#pragma omp parallel for schedule(static)
        for (std::size_t p = 0; p < n; ++p) {
            double s = (xa[p] - lo) / len;
            if (s >= 0.0 && s < 1.0) continue;
            s -= std::floor(s);
            double q = lo + s * len;
            if (q >= lo + len) q = lo; // round-off can land exactly on the upper face
            xa[p] = q;
        }
    }
}

} // namespace fieldkit
