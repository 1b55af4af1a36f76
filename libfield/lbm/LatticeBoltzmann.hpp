#pragma once
// The lattice Boltzmann state of METHODS §4 and its step, in lattice units: populations stored
// structure-of-arrays in double or float, in two buffers (the fused kernel reads one and writes
// the other) or in one (the AA pattern, Bailey et al. 2009: even steps collide in place and
// store each f_q* in the opposite slot, odd steps read from the neighbours and push back),
// boundaries as link passes. The lattice, collision model, precision and streaming are chosen
// at run time; each combination is a compiled kernel. Whatever the streaming, population(),
// the moments and the files see the physical f_q(x) before the next collision.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <variant>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "core/Vec3.hpp"
#include "lbm/BoundaryLinks.hpp"
#include "lbm/Collision.hpp"
#include "lbm/Lattice.hpp"

namespace fieldkit::parallel {
class Communicator;
class SlabDecomposition;
} // namespace fieldkit::parallel

namespace fieldkit::lbm {

enum class Precision { float64, float32 };
enum class Streaming { twoLattice, inPlace };

// The populations of this rank's nodes as a field of Q components in storage precision.
using PopulationField = std::variant<Field<double>, Field<float>>;

// Runs one named stage of a step, work(), as the caller likes (a solver times each stage).
using StageRunner = std::function<void(const char* stage, const std::function<void()>& work)>;

struct LbmSettings {
    LatticeType lattice = LatticeType::D3Q19;
    CollisionModel collision = CollisionModel::bgk;
    Relaxation relaxation;
    std::array<double, 3> g{0, 0, 0}; // body acceleration, lattice units (F = ρ g)
    Precision precision = Precision::float64;
    Streaming streaming = Streaming::twoLattice;
};

class LatticeBoltzmann {
public:
    virtual ~LatticeBoltzmann() = default;

    // grid: cell counts (and the file grid of the populations); faces in lattice units;
    // solid: 1 on obstacle nodes (nullptr: none); solidDistance: the obstacles' signed distance
    // at the nodes (negative in solids, any length unit) for interpolated bounce-back on them
    // (nullptr: half-way bounce-back), BoundaryLinks.hpp.
    static std::unique_ptr<LatticeBoltzmann> create(const Grid& grid, const LatticeFaces& faces,
                                                    const Field<std::uint8_t>* solid,
                                                    const LbmSettings& settings,
                                                    const ScalarField* solidDistance = nullptr);
    // This rank's slab of a parallel run (slabs.localGrid()); solid, solidDistance: its slab.
    // The nodes and every accessor below use the lattice's (global) indices over the slab; the
    // totals are this slab's. Each step ends with the population halo exchange with the ranks
    // across the slab's z faces (PopulationHalo.hpp), so the populations are the serial
    // run's bit for bit. With one rank it is create(grid, ...).
    static std::unique_ptr<LatticeBoltzmann>
    create(const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm,
           const LatticeFaces& faces, const Field<std::uint8_t>* solid, const LbmSettings& settings,
           const ScalarField* solidDistance = nullptr);

    virtual LatticeInfo lattice() const = 0;
    virtual const LbmSettings& settings() const = 0;
    virtual const BoundaryLinks& links() const = 0;
    virtual bool isFluid(int i, int j, int k) const = 0;
    // The memory the populations take (both buffers for two lattices, one in place).
    virtual std::int64_t populationBytes() const = 0;

    // Populations from ρ (nullptr: 1), u and, when gradU is given (9 components, 3 a + b =
    // ∂u_a/∂x_b, lattice units), the non-equilibrium part of the Chapman–Enskog expansion,
    // f_q = f_q^eq(ρ, u) − w_q ρ τ / c_s² Q_q : S with Q_q = c_q c_q − c_s² I and S the strain
    // rate ½(∇u + ∇uᵀ) (τ: the relaxation time that sets ν), so that the start carries the
    // viscous stress of u instead of ringing it in as sound (issue 20). Neither changes ρ or
    // ρu (Σ_q w_q Q_q = 0 = Σ_q w_q c_q Q_q). Solid nodes: equilibrium at rest.
    virtual void initialise(const ScalarField* rho, const VectorField& u,
                            const Field<double>* gradU) = 0;
    void initialiseEquilibrium(const ScalarField* rho, const VectorField& u) {
        initialise(rho, u, nullptr);
    }
    // One step in its stages, in this order, each run through `stage` under its name:
    // "boundaries" (the outlets' velocities, read before the sweep), "streamCollide" (the fused
    // sweep), "boundaries" (periodic images, walls and lids, inlets, outlets), "halo" (the
    // populations across the slab faces of a parallel run; not run serially), "obstacles"
    // (bounce-back on solids and its momentum exchange, last: interpolated links read what the
    // periodic images and the halo bring).
    virtual void step(const StageRunner& stage) = 0;
    void step(); // the same stages, untimed
    // The force on the obstacles by momentum exchange during the last step (lattice units).
    virtual Vec3 obstacleForce() const = 0;
    // Its moment Σ x_w × F_link about the cell-index origin (cell centre i at i; lattice units).
    virtual Vec3 obstacleMoment() const = 0;

    // ρ, u with ρu = Σ c f + F/2, and (when stress is given, 6 components xx yy zz xy yz zx)
    // σ = −(1 − 1/(2τ)) [Σ c cᵀ (f − f^eq) + ½(F uᵀ + u Fᵀ)]; 0 on solid nodes.
    virtual void moments(ScalarField& rho, VectorField& u, Field<double>* stress) const = 0;
    virtual double totalMass() const = 0;   // Σ_x Σ_q f over fluid nodes
    virtual Vec3 totalMomentum() const = 0; // Σ_x (Σ_q c f + F/2) over fluid nodes
    virtual bool allFinite() const = 0;     // every fluid population finite

    // The populations f_q(i, j, k) before the next collision (the layout-aware accessor).
    virtual double population(int q, int i, int j, int k) const = 0;
    virtual void setPopulation(int q, int i, int j, int k, double value) = 0;

    // The populations as a Q-component field in storage precision, and back (bit-exact), in the
    // natural order f_q(x) for both streamings: a restart continues bit-identically with either,
    // since an in-place lattice's even and odd steps compute the same values. The field holds
    // what the slots hold: f_q, or f_q − w_q when storesDeviations() (FP32, Storage.hpp).
    // Solid nodes hold 0. The solver writes it as the (Q, nz, ny, nx) dataset `f`.
    virtual PopulationField populations() const = 0;
    // Bytes this rank sends to its neighbours per step (0 serially).
    virtual std::int64_t haloBytesPerStep() const = 0;
    // f of populations()' precision; holdsDeviations: f holds f_q − w_q (else f_q, converted
    // where the storage differs).
    virtual void setPopulations(const PopulationField& f, bool holdsDeviations) = 0;
    virtual bool storesDeviations() const = 0;
};

} // namespace fieldkit::lbm
