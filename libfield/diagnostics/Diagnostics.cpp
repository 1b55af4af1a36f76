#include "diagnostics/Diagnostics.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "core/Loop.hpp"
#include "parallel/Halo.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit {

std::vector<std::string> diagnosticsColumns(bool withOmega) {
    std::vector<std::string> c{"mass",
                               "momentum_x",
                               "momentum_y",
                               "momentum_z",
                               "angularMomentum_x",
                               "angularMomentum_y",
                               "angularMomentum_z",
                               "kineticEnergy",
                               "enstrophy",
                               "helicity",
                               "dissipation",
                               "maxDivergence"};
    if (withOmega) c.push_back("maxDivergenceOmega");
    return c;
}

std::vector<double> diagnosticsValues(const Diagnostics& d) {
    std::vector<double> v{d.mass,
                          d.momentum[0],
                          d.momentum[1],
                          d.momentum[2],
                          d.angularMomentum[0],
                          d.angularMomentum[1],
                          d.angularMomentum[2],
                          d.kineticEnergy,
                          d.enstrophy,
                          d.helicity,
                          d.dissipation,
                          d.maxDivergence};
    if (d.maxDivergenceOmega) v.push_back(*d.maxDivergenceOmega);
    return v;
}

std::string diagnosticsDefinitions(const Grid& grid, const char* divergence) {
    const Vec3 c = grid.centre();
    std::ostringstream s;
    s.precision(17);
    s << "METHODS.md section 6: mass = sum m; momentum = sum m v; angularMomentum = sum m (x - "
         "x_c) x v"
         " (+ APIC affine part) about x_c = ("
      << c[0] << " " << c[1] << " " << c[2]
      << "); kineticEnergy = 1/2 sum m|v|^2 / sum m; enstrophy = 1/2 <|omega|^2>; helicity = "
         "<u.omega>;"
         " dissipation = 2 nu enstrophy; maxDivergence = max |div U| ("
      << divergence << ")";
    return s.str();
}

namespace {

double densityAt(const ScalarField* rho, double rho0, int i, int j, int k) {
    return rho ? (*rho)(i, j, k) : rho0;
}

// d(component c)/d(axis a) at a cell, second-order central, one-sided second order at walls.
double centralDerivative(const FieldView<const double>& v, const Grid& g, int c, int a, int i,
                         int j, int k) {
    const int n = g.cells(a);
    const double h = g.spacing(a);
    Index3 idx{i, j, k};
    // A periodic axis that a slab does not span is read from its ghost planes, unwrapped.
    const bool wrap = g.periodic(a) && g.local().lo[a] == 0 && g.local().hi[a] == n - 1;
    auto at = [&](int shift) {
        Index3 q = idx;
        q[a] += shift;
        if (wrap) q[a] = ((q[a] % n) + n) % n;
        return v(q[0], q[1], q[2], c);
    };
    if (g.periodic(a)) return (at(1) - at(-1)) / (2 * h);
    if (n == 1) return 0.0;
    const int pos = idx[a];
    if (n == 2) return pos == 0 ? (at(1) - at(0)) / h : (at(0) - at(-1)) / h;
    if (pos == 0) return (-3 * at(0) + 4 * at(1) - at(2)) / (2 * h);
    if (pos == n - 1) return (3 * at(0) - 4 * at(-1) + at(-2)) / (2 * h);
    return (at(1) - at(-1)) / (2 * h);
}

} // namespace

double gridMass(const Grid& g, const ScalarField* rho, double rho0) {
    if (!rho) return rho0 * g.cellVolume() * double(g.cellCount());
    return g.cellVolume() *
           parallelSum(g.local(), [&](int i, int j, int k) { return (*rho)(i, j, k); });
}

Vec3 gridMomentum(const VectorField& U, const ScalarField* rho, double rho0) {
    const auto u = U.view();
    return U.grid().cellVolume() * parallelSum(U.interior(), [&](int i, int j, int k) -> Vec3 {
               return densityAt(rho, rho0, i, j, k) *
                      Vec3(u(i, j, k, 0), u(i, j, k, 1), u(i, j, k, 2));
           });
}

Vec3 gridAngularMomentum(const VectorField& U, const ScalarField* rho, double rho0) {
    const Grid& g = U.grid();
    const Vec3 c = g.centre();
    const auto u = U.view();
    return g.cellVolume() * parallelSum(U.interior(), [&](int i, int j, int k) -> Vec3 {
               const Vec3 r = g.minimumImage(g.cellCentre(i, j, k), c);
               const Vec3 v(u(i, j, k, 0), u(i, j, k, 1), u(i, j, k, 2));
               return densityAt(rho, rho0, i, j, k) * r.cross(v);
           });
}

double gridKineticEnergy(const VectorField& U, const ScalarField* rho, double rho0) {
    const auto u = U.view();
    const double energy = parallelSum(U.interior(), [&](int i, int j, int k) {
        const double s = u(i, j, k, 0) * u(i, j, k, 0) + u(i, j, k, 1) * u(i, j, k, 1) +
                         u(i, j, k, 2) * u(i, j, k, 2);
        return 0.5 * densityAt(rho, rho0, i, j, k) * s;
    });
    const double mass =
        rho ? parallelSum(U.interior(), [&](int i, int j, int k) { return (*rho)(i, j, k); })
            : rho0 * double(U.interior().count());
    return energy / mass;
}

double enstrophyOf(const VectorField& omega) {
    const auto w = omega.view();
    const double s = parallelSum(omega.interior(), [&](int i, int j, int k) {
        return w(i, j, k, 0) * w(i, j, k, 0) + w(i, j, k, 1) * w(i, j, k, 1) +
               w(i, j, k, 2) * w(i, j, k, 2);
    });
    return 0.5 * s / double(omega.interior().count());
}

double helicityOf(const VectorField& U, const VectorField& omega) {
    const auto u = U.view();
    const auto w = omega.view();
    const double s = parallelSum(U.interior(), [&](int i, int j, int k) {
        return u(i, j, k, 0) * w(i, j, k, 0) + u(i, j, k, 1) * w(i, j, k, 1) +
               u(i, j, k, 2) * w(i, j, k, 2);
    });
    return s / double(U.interior().count());
}

double maxCentralDivergence(const VectorField& v) {
    const Grid& g = v.grid();
    const auto view = v.view();
    return parallelMax(v.interior(), [&](int i, int j, int k) {
        double div = 0;
        for (int a = 0; a < 3; ++a) div += centralDerivative(view, g, a, a, i, j, k);
        return std::abs(div);
    });
}

void centralCurl(const VectorField& u, VectorField& omega) {
    const Grid& g = u.grid();
    const auto view = u.view();
    auto w = omega.view();
    parallelFor(u.interior(), [&](int i, int j, int k) {
        auto d = [&](int c, int a) { return centralDerivative(view, g, c, a, i, j, k); };
        w(i, j, k, 0) = d(2, 1) - d(1, 2);
        w(i, j, k, 1) = d(0, 2) - d(2, 0);
        w(i, j, k, 2) = d(1, 0) - d(0, 1);
    });
}

void centralGradient(const VectorField& u, Field<double>& gradU) {
    const Grid& g = u.grid();
    const auto view = u.view();
    auto out = gradU.view();
    parallelFor(u.interior(), [&](int i, int j, int k) {
        for (int c = 0; c < 3; ++c)
            for (int a = 0; a < 3; ++a)
                out(i, j, k, 3 * c + a) = centralDerivative(view, g, c, a, i, j, k);
    });
}

void vorticityOf(const VectorField& U, VectorField& omega, Spectral* spectral) {
    const Grid& g = U.grid();
    if (!g.fullyPeriodic()) {
        centralCurl(U, omega);
    } else if (spectral) {
        spectral->curl(U, omega);
    } else {
        Spectral local(g, FftPlanner::estimate);
        local.curl(U, omega);
    }
}

double particleMass(const ParticleSet& p) {
    return parallelSumN(p.size(), [&](std::size_t n) { return p.mass[n]; });
}

Vec3 particleMomentum(const ParticleSet& p) {
    return parallelSumN(p.size(), [&](std::size_t n) -> Vec3 { return p.mass[n] * p.velocity(n); });
}

Vec3 particleAngularMomentum(const ParticleSet& p, const Grid& g, const InertiaOf& inertia) {
    const Vec3 c = g.centre();
    const bool affine = p.hasAffine() && inertia;
    return parallelSumN(p.size(), [&](std::size_t n) -> Vec3 {
        const Vec3 x = p.position(n);
        Vec3 l = g.minimumImage(x, c).cross(p.velocity(n));
        if (affine) {
            // ℓ_p = ε : B_pᵀ with B_p = C_p D_p (METHODS §6)
            Mat3 B;
            for (int a = 0; a < 3; ++a) B.row(a) = p.affine(n).row(a) * inertia(x, a);
            l += Vec3(B(2, 1) - B(1, 2), B(0, 2) - B(2, 0), B(1, 0) - B(0, 1));
        }
        return p.mass[n] * l;
    });
}

double particleKineticEnergy(const ParticleSet& p) {
    const double e = parallelSumN(
        p.size(), [&](std::size_t n) { return 0.5 * p.mass[n] * p.velocity(n).squaredNorm(); });
    const double m = particleMass(p);
    return m > 0 ? e / m : 0.0;
}

Diagnostics computeDiagnostics(const DiagnosticsInput& in) {
    const Grid& g = *in.grid;
    const VectorField& U = *in.U;
    Diagnostics d;
    if (in.particles && in.particles->size() > 0) {
        d.mass = particleMass(*in.particles);
        d.momentum = particleMomentum(*in.particles);
        d.angularMomentum = particleAngularMomentum(*in.particles, g, in.inertia);
        d.kineticEnergy = particleKineticEnergy(*in.particles);
    } else {
        d.mass = gridMass(g, in.rho, in.rho0);
        d.momentum = gridMomentum(U, in.rho, in.rho0);
        d.angularMomentum = gridAngularMomentum(U, in.rho, in.rho0);
        d.kineticEnergy = gridKineticEnergy(U, in.rho, in.rho0);
    }
    if (in.omega) {
        d.enstrophy = enstrophyOf(*in.omega);
        d.helicity = helicityOf(U, *in.omega);
        d.maxDivergenceOmega = maxCentralDivergence(*in.omega);
    } else {
        VectorField omega(g, 3);
        vorticityOf(U, omega, in.spectral);
        d.enstrophy = enstrophyOf(omega);
        d.helicity = helicityOf(U, omega);
    }
    d.dissipation = 2 * in.nu * d.enstrophy;
    d.maxDivergence = in.maxDivergence ? *in.maxDivergence : maxCentralDivergence(U);
    return d;
}

namespace {

// METHODS §6 from the particles of every rank's slab: each rank's partial sums (deterministic
// within the rank), combined by one Communicator::sum.
Diagnostics particleDiagnosticsOnSlabs(const DiagnosticsInput& in,
                                       const parallel::SlabDecomposition& slabs,
                                       const parallel::Communicator& comm) {
    const Grid& g = *in.grid;
    const ParticleSet& particles = *in.particles;
    // Two ghost planes: with walls the curl's one-sided differences at a z wall reach two
    // planes in, beyond a slab of one plane.
    const VectorField U = parallel::withGhosts(*in.U, 2, slabs, comm);
    VectorField curl;
    if (!in.omega) {
        curl = VectorField(in.U->grid(), 3);
        if (in.spectral)
            in.spectral->curl(*in.U, curl);
        else
            centralCurl(U, curl);
    }
    const VectorField omega = parallel::withGhosts(in.omega ? *in.omega : curl, 1, slabs, comm);
    const double share = double(U.interior().count()) / double(g.cellCount());
    const Vec3 p = particleMomentum(particles);
    const Vec3 l = particleAngularMomentum(particles, g, in.inertia);
    const double energy = parallelSumN(particles.size(), [&](std::size_t n) {
        return 0.5 * particles.mass[n] * particles.velocity(n).squaredNorm();
    });
    double sums[12] = {particleMass(particles),
                       p[0],
                       p[1],
                       p[2],
                       l[0],
                       l[1],
                       l[2],
                       energy,
                       share * enstrophyOf(omega),
                       share * helicityOf(U, omega),
                       double(particles.size()),
                       share * gridKineticEnergy(U, nullptr, in.rho0)};
    comm.sum(std::span<double>(sums));
    Diagnostics d;
    if (sums[10] > 0) {
        d.mass = sums[0];
        d.momentum = Vec3(sums[1], sums[2], sums[3]);
        d.angularMomentum = Vec3(sums[4], sums[5], sums[6]);
        d.kineticEnergy = sums[0] > 0 ? sums[7] / sums[0] : 0.0;
    } else { // no particle anywhere: the grid's values, as serially
        d.mass = gridMass(g, nullptr, in.rho0);
        const Vec3 gp = gridMomentum(U, nullptr, in.rho0);
        const Vec3 gl = gridAngularMomentum(U, nullptr, in.rho0);
        double grid[6] = {gp[0], gp[1], gp[2], gl[0], gl[1], gl[2]};
        comm.sum(std::span<double>(grid));
        d.momentum = Vec3(grid[0], grid[1], grid[2]);
        d.angularMomentum = Vec3(grid[3], grid[4], grid[5]);
        d.kineticEnergy = sums[11];
    }
    d.enstrophy = sums[8];
    d.helicity = sums[9];
    d.dissipation = 2 * in.nu * d.enstrophy;
    if (in.omega) d.maxDivergenceOmega = comm.max(maxCentralDivergence(omega));
    d.maxDivergence = in.maxDivergence ? *in.maxDivergence : comm.max(maxCentralDivergence(U));
    return d;
}

// METHODS §6 from a density field on the slabs (lbm3d): mass Σ ρ ΔV, energy Σ ½ρ|u|² / Σ ρ,
// the vorticity from the given omega, the distributed curl, or central differences.
Diagnostics densityDiagnosticsOnSlabs(const DiagnosticsInput& in,
                                      const parallel::SlabDecomposition& slabs,
                                      const parallel::Communicator& comm) {
    const VectorField& U = *in.U;
    const Grid& g = U.grid();
    // Two ghost planes: the one-sided differences at a z wall reach two planes in, beyond a
    // slab of one plane.
    const VectorField ghosted = parallel::withGhosts(U, 2, slabs, comm);
    VectorField curl;
    if (!in.omega) {
        curl = VectorField(g, 3);
        if (in.spectral)
            in.spectral->curl(U, curl);
        else
            centralCurl(ghosted, curl);
    }
    const VectorField& omega = in.omega ? *in.omega : curl;
    const auto u = U.view();
    const auto rho = in.rho->view();
    const double density =
        parallelSum(g.local(), [&](int i, int j, int k) { return rho(i, j, k); });
    const double energy = parallelSum(g.local(), [&](int i, int j, int k) {
        return 0.5 * rho(i, j, k) *
               (u(i, j, k, 0) * u(i, j, k, 0) + u(i, j, k, 1) * u(i, j, k, 1) +
                u(i, j, k, 2) * u(i, j, k, 2));
    });
    const double share = double(g.local().count()) / double(g.cellCount());
    const Vec3 p = gridMomentum(U, in.rho, 0);
    const Vec3 l = gridAngularMomentum(U, in.rho, 0);
    double sums[10] = {density,
                       energy,
                       p[0],
                       p[1],
                       p[2],
                       l[0],
                       l[1],
                       l[2],
                       share * enstrophyOf(omega),
                       share * helicityOf(U, omega)};
    comm.sum(std::span<double>(sums));
    Diagnostics d;
    d.mass = g.cellVolume() * sums[0];
    d.kineticEnergy = sums[1] / sums[0];
    d.momentum = Vec3(sums[2], sums[3], sums[4]);
    d.angularMomentum = Vec3(sums[5], sums[6], sums[7]);
    d.enstrophy = sums[8];
    d.helicity = sums[9];
    d.dissipation = 2 * in.nu * d.enstrophy;
    if (in.omega) d.maxDivergenceOmega = comm.max(maxCentralDivergence(omega));
    d.maxDivergence = comm.max(maxCentralDivergence(ghosted));
    return d;
}

} // namespace

Diagnostics computeDiagnostics(const DiagnosticsInput& in, const parallel::SlabDecomposition& slabs,
                               const parallel::Communicator& comm) {
    if (!comm.isParallel()) return computeDiagnostics(in);
    if (in.rho) return densityDiagnosticsOnSlabs(in, slabs, comm);
    if (in.particles) return particleDiagnosticsOnSlabs(in, slabs, comm);
    if (!in.omega) throw std::invalid_argument("computeDiagnostics on slabs: grid U and omega");
    const Grid& g = *in.grid;
    const VectorField U = parallel::withGhosts(*in.U, 1, slabs, comm);
    const VectorField omega = parallel::withGhosts(*in.omega, 1, slabs, comm);
    const double share = double(U.interior().count()) / double(g.cellCount());
    const Vec3 p = gridMomentum(U, nullptr, in.rho0);
    const Vec3 l = gridAngularMomentum(U, nullptr, in.rho0);
    double sums[9] = {p[0],
                      p[1],
                      p[2],
                      l[0],
                      l[1],
                      l[2],
                      share * gridKineticEnergy(U, nullptr, in.rho0),
                      share * enstrophyOf(omega),
                      share * helicityOf(U, omega)};
    comm.sum(std::span<double>(sums));
    Diagnostics d;
    d.mass = gridMass(g, nullptr, in.rho0);
    d.momentum = Vec3(sums[0], sums[1], sums[2]);
    d.angularMomentum = Vec3(sums[3], sums[4], sums[5]);
    d.kineticEnergy = sums[6];
    d.enstrophy = sums[7];
    d.helicity = sums[8];
    d.dissipation = 2 * in.nu * d.enstrophy;
    d.maxDivergenceOmega = comm.max(maxCentralDivergence(omega));
    d.maxDivergence = comm.max(maxCentralDivergence(U));
    return d;
}

} // namespace fieldkit
