#include "lbm/LatticeBoltzmann.hpp"

#include <cmath>
#include <cstdlib>
#include <new>
#include <optional>
#include <utility>

#include "core/Allocation.hpp"
#include "core/Loop.hpp"
#include "lbm/PopulationHalo.hpp"
#include "lbm/Storage.hpp"
#include "lbm/StreamCollide.hpp"
#include "parallel/Halo.hpp"
#include "parallel/SlabDecomposition.hpp"

namespace fieldkit::lbm {

std::string_view toString(CollisionModel m) {
    switch (m) {
    case CollisionModel::bgk: return "bgk";
    case CollisionModel::trt: return "trt";
    case CollisionModel::regularized: return "regularized";
    case CollisionModel::none: return "none";
    }
    return "?";
}

namespace {

// Node loops over small grids run on one thread (see parallelThreshold).
template <class F>
void forEachNode(const Box& b, F&& f) {
    if (b.count() > parallelThreshold)
        parallelFor(b, f);
    else
        loopSerial(b, f);
}

template <class T>
struct AlignedBuffer {
    struct Free {
        void operator()(T* p) const { freeAligned(p); }
    };
    std::unique_ptr<T[], Free> data;
    explicit AlignedBuffer(std::int64_t n) {
        if (n == 0) return;
        data.reset(static_cast<T*>(allocateAligned(sizeof(T) * std::size_t(n), 64)));
        std::fill(data.get(), data.get() + n, T(0));
    }
};

// The slab's planes as the layout's cells.
Index3 slabCells(const Grid& grid) {
    const Box& b = grid.local();
    return {grid.cells(0), grid.cells(1), b.size(2)};
}

// Where a lattice lies: the whole grid, or a slab with halo faces towards its peers.
SlabFrame frameOf(const Grid& grid, const HaloPeers& peers) {
    return {grid.cells(), grid.local().lo[2], {peers.rank[0] >= 0, peers.rank[1] >= 0}};
}

template <class L, class T>
class LatticeBoltzmannOf final : public LatticeBoltzmann {
public:
    // grid's local box is the slab (the whole grid serially); with a halo, solid holds the
    // planes across the halo faces as ghosts.
    LatticeBoltzmannOf(const Grid& grid, const LatticeFaces& faces,
                       const Field<std::uint8_t>* solid, const Field<double>* distance,
                       const LbmSettings& settings, std::unique_ptr<PopulationHalo> halo = nullptr)
        : grid_(grid), settings_(settings), layout_(slabCells(grid), sizeof(T)),
          z0_(grid.local().lo[2]), halo_(std::move(halo)),
          links_(buildBoundaryLinks(latticeInfo<L>(), layout_, faces, solid, LinkStep::afterPush,
                                    frameOf(grid, peers()), distance)),
          a_(layout_.size(L::Q)), b_(inPlace() ? 0 : layout_.size(L::Q)), solid_(grid, 1) {
        if (inPlace())
            localLinks_ =
                buildBoundaryLinks(latticeInfo<L>(), layout_, faces, solid, LinkStep::afterLocal,
                                   frameOf(grid, peers()), distance);
        if (solid) {
            const auto from = solid->view();
            auto to = solid_.view();
            loopSerial(grid.local(), [&](int i, int j, int k) { to(i, j, k) = from(i, j, k); });
        }
        updateOffsets();
        forced_ = settings.g[0] != 0 || settings.g[1] != 0 || settings.g[2] != 0;
        if (settings.collision == CollisionModel::none) forced_ = false;
    }

    LatticeInfo lattice() const override { return latticeInfo<L>(); }
    const LbmSettings& settings() const override { return settings_; }
    const BoundaryLinks& links() const override { return links_; }
    bool isFluid(int i, int j, int k) const override { return solid_(i, j, k) == 0; }
    std::int64_t populationBytes() const override {
        return (inPlace() ? 1 : 2) * layout_.size(L::Q) * std::int64_t(sizeof(T));
    }
    std::int64_t haloBytesPerStep() const override {
        if (!halo_) return 0;
        const BoundaryLinks& l = inPlace() ? localLinks_ : links_;
        return std::int64_t(sizeof(T)) *
               std::int64_t(l.haloSend[0].size() * (peers().rank[0] >= 0) +
                            l.haloSend[1].size() * (peers().rank[1] >= 0));
    }

    void initialise(const ScalarField* rho, const VectorField& u,
                    const Field<double>* gradU) override {
        T* f = current();
        const double tau = settings_.relaxation.tau;
        forEachNode(grid_.local(), [&](int i, int j, int k) {
            const bool fluid = isFluid(i, j, k);
            const double r = fluid && rho ? (*rho)(i, j, k) : 1.0;
            const double v[3] = {fluid ? u(i, j, k, 0) : 0.0, fluid ? u(i, j, k, 1) : 0.0,
                                 fluid ? u(i, j, k, 2) : 0.0};
            const double usq = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            double strain[3][3] = {};
            if (fluid && gradU)
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b)
                        strain[a][b] =
                            0.5 * ((*gradU)(i, j, k, 3 * a + b) + (*gradU)(i, j, k, 3 * b + a));
            const std::int64_t n = node(i, j, k);
            for (int q = 0; q < L::Q; ++q) {
                double qs = 0; // Q_q : S with c_s² = 1/3
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b)
                        qs += (L::c[q][a] * L::c[q][b] - (a == b ? 1.0 / 3.0 : 0.0)) * strain[a][b];
                const double neq = -3.0 * L::w[q] * r * tau * qs;
                f[offset_[q] + n] = T((storesDeviation<T> ? equilibriumDeviation<L>(q, r, v, usq)
                                                          : equilibrium<L>(q, r, v, usq)) +
                                      neq);
            }
        });
    }

    void step(const StageRunner& stage) override {
        T* src = current();
        if (!links_.outlets.empty())
            stage("boundaries", [&] {
                outletVelocities<L>(src, offset_, links_.outlets, gUsed(), outletVelocity_);
            });
        if (!inPlace()) {
            T* dst = other();
            stage("streamCollide", [&] { sweep<Sweep::push>(src, dst); });
            applyLinks(dst, links_, stage);
            currentIsA_ = !currentIsA_;
        } else if (evenNext_) {
            stage("streamCollide", [&] { sweep<Sweep::aaEven>(src, src); });
            applyLinks(src, localLinks_, stage);
            evenNext_ = false;
        } else {
            stage("streamCollide", [&] { sweep<Sweep::aaOdd>(src, src); });
            applyLinks(src, links_, stage);
            evenNext_ = true;
        }
        updateOffsets();
    }

    Vec3 obstacleForce() const override { return exchange_.head<3>(); }
    Vec3 obstacleMoment() const override { return exchange_.tail<3>(); }

    void moments(ScalarField& rho, VectorField& u, Field<double>* stress) const override {
        const T* f = current();
        const double* g = gUsed();
        const double stressFactor = -(1.0 - 0.5 / settings_.relaxation.tau);
        forEachNode(grid_.local(), [&](int i, int j, int k) {
            if (!isFluid(i, j, k)) {
                rho(i, j, k) = 0;
                for (int a = 0; a < 3; ++a) u(i, j, k, a) = 0;
                if (stress)
                    for (int c = 0; c < 6; ++c) (*stress)(i, j, k, c) = 0;
                return;
            }
            double fl[L::Q];
            const std::int64_t n = node(i, j, k);
            for (int q = 0; q < L::Q; ++q) fl[q] = value(f, q, n);
            const NodeMoments m = nodeMoments<L>(fl, g);
            rho(i, j, k) = m.rho;
            for (int a = 0; a < 3; ++a) u(i, j, k, a) = m.u[a];
            if (!stress) return;
            const double usq = m.u[0] * m.u[0] + m.u[1] * m.u[1] + m.u[2] * m.u[2];
            double p[6] = {0, 0, 0, 0, 0, 0};
            for (int q = 0; q < L::Q; ++q) {
                const double d = fl[q] - equilibrium<L>(q, m.rho, m.u, usq);
                const auto& c = L::c[std::size_t(q)];
                p[0] += c[0] * c[0] * d, p[1] += c[1] * c[1] * d, p[2] += c[2] * c[2] * d;
                p[3] += c[0] * c[1] * d, p[4] += c[1] * c[2] * d, p[5] += c[2] * c[0] * d;
            }
            const double F[3] = {m.rho * g[0], m.rho * g[1], m.rho * g[2]};
            const int ab[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {2, 0}};
            for (int c = 0; c < 6; ++c) {
                const int a = ab[c][0], b = ab[c][1];
                const double forcing = 0.5 * (F[a] * m.u[b] + m.u[a] * F[b]);
                (*stress)(i, j, k, c) = stressFactor * (p[c] + forcing);
            }
        });
    }

    double totalMass() const override {
        const T* f = current();
        return parallelSum(grid_.local(), [&](int i, int j, int k) {
            if (!isFluid(i, j, k)) return 0.0;
            const std::int64_t n = node(i, j, k);
            double s = 0;
            for (int q = 0; q < L::Q; ++q) s += value(f, q, n);
            return s;
        });
    }

    Vec3 totalMomentum() const override {
        const T* f = current();
        const double* g = gUsed();
        return parallelSum(grid_.local(), [&](int i, int j, int k) -> Vec3 {
            if (!isFluid(i, j, k)) return Vec3::Zero();
            const std::int64_t n = node(i, j, k);
            Vec3 s = Vec3::Zero();
            double r = 0;
            for (int q = 0; q < L::Q; ++q) {
                const double v = value(f, q, n);
                r += v;
                for (int a = 0; a < 3; ++a) s[a] += L::c[std::size_t(q)][a] * v;
            }
            return s + 0.5 * r * Vec3(g[0], g[1], g[2]);
        });
    }

    bool allFinite() const override {
        const T* f = current();
        const double bad = parallelMax(grid_.local(), [&](int i, int j, int k) {
            if (!isFluid(i, j, k)) return 0.0;
            const std::int64_t n = node(i, j, k);
            for (int q = 0; q < L::Q; ++q)
                if (!std::isfinite(double(f[offset_[q] + n]))) return 1.0;
            return 0.0;
        });
        return bad == 0.0;
    }

    double population(int q, int i, int j, int k) const override {
        return value(current(), q, node(i, j, k));
    }
    void setPopulation(int q, int i, int j, int k, double value) override {
        current()[offset_[std::size_t(q)] + node(i, j, k)] = T(value - storageShift<L, T>(q));
    }
    bool storesDeviations() const override { return storesDeviation<T>; }

    PopulationField populations() const override {
        Field<T> out(grid_, L::Q);
        const T* f = current();
        auto v = out.view();
        // Solid nodes hold no populations, only what the link passes last put in their slots
        // (which differs between the streamings and is never read before it is written): 0.
        forEachNode(grid_.local(), [&](int i, int j, int k) {
            const std::int64_t n = node(i, j, k);
            const bool fluid = isFluid(i, j, k);
            for (int q = 0; q < L::Q; ++q) v(i, j, k, q) = fluid ? f[offset_[q] + n] : T(0);
        });
        return PopulationField(std::move(out));
    }

    void setPopulations(const PopulationField& field, bool holdsDeviations) override {
        const Field<T>& in = std::get<Field<T>>(field);
        T* f = current();
        const auto v = in.view();
        const bool convert = holdsDeviations != storesDeviation<T>;
        forEachNode(grid_.local(), [&](int i, int j, int k) {
            const std::int64_t n = node(i, j, k);
            for (int q = 0; q < L::Q; ++q) {
                const double w = L::w[std::size_t(q)];
                f[offset_[q] + n] =
                    convert ? T(double(v(i, j, k, q)) + (holdsDeviations ? w : -w)) : v(i, j, k, q);
            }
        });
    }

private:
    // f_q at node index n of buffer f, whatever the slot holds (Storage.hpp).
    double value(const T* f, int q, std::int64_t n) const {
        return double(f[offset_[std::size_t(q)] + n]) + storageShift<L, T>(q);
    }

    // Node index of (i, j, k) of the lattice in this slab's layout.
    std::int64_t node(int i, int j, int k) const { return layout_.node(i, j, k - z0_); }
    HaloPeers peers() const { return halo_ ? halo_->peers() : HaloPeers{}; }

    T* current() { return currentIsA_ ? a_.data.get() : b_.data.get(); }
    const T* current() const { return currentIsA_ ? a_.data.get() : b_.data.get(); }
    T* other() { return currentIsA_ ? b_.data.get() : a_.data.get(); }
    const double* gUsed() const { return forced_ ? settings_.g.data() : zero_; }
    bool inPlace() const { return settings_.streaming == Streaming::inPlace; }

    // Where f_q(x) is before the next collision: (x, q), or after an AA even step (x − c_q, q̄),
    // which is a ghost or solid slot for boundary links, filled by the local link pass.
    void updateOffsets() {
        const bool shifted = inPlace() && !evenNext_;
        for (int q = 0; q < L::Q; ++q)
            offset_[std::size_t(q)] =
                shifted ? opposite(q) * layout_.stride - layout_.shift(L::c[std::size_t(q)])
                        : q * layout_.stride;
    }

    // The boundary passes and the halo exchange; the solid links last, since interpolated ones
    // read values that periodic copies and the halo bring.
    void applyLinks(T* f, const BoundaryLinks& links, const StageRunner& stage) {
        stage("boundaries", [&] {
            applyCopyLinks(f, links.copies);
            applyOutletLinks<L>(f, links.outlets, outletVelocity_);
        });
        if (halo_) stage("halo", [&] { halo_->exchange(f, links); });
        stage("obstacles", [&] { exchange_ = applySolidLinks<L>(f, links.solids); });
    }

    template <Sweep P>
    void sweep(const T* src, T* dst) {
        switch (settings_.collision) {
        case CollisionModel::bgk: sweep<P, CollisionModel::bgk>(src, dst); break;
        case CollisionModel::trt: sweep<P, CollisionModel::trt>(src, dst); break;
        case CollisionModel::regularized: sweep<P, CollisionModel::regularized>(src, dst); break;
        case CollisionModel::none: sweep<P, CollisionModel::none>(src, dst); break;
        }
    }

    template <Sweep P, CollisionModel M>
    void sweep(const T* src, T* dst) {
        const Relaxation& r = settings_.relaxation;
        if constexpr (M == CollisionModel::none)
            streamCollide<L, P, T, M, false>(src, dst, layout_, links_.spans, r, zero_);
        else if (forced_)
            streamCollide<L, P, T, M, true>(src, dst, layout_, links_.spans, r, settings_.g.data());
        else
            streamCollide<L, P, T, M, false>(src, dst, layout_, links_.spans, r, zero_);
    }

    Grid grid_;
    LbmSettings settings_;
    Layout layout_;
    int z0_ = 0; // the slab's first plane
    std::unique_ptr<PopulationHalo> halo_;
    BoundaryLinks links_;
    BoundaryLinks localLinks_; // in place: the links after an even (local) sweep
    AlignedBuffer<T> a_, b_;   // in place: a_ only
    Field<std::uint8_t> solid_;
    bool currentIsA_ = true;
    bool evenNext_ = true; // in place: the next step is an even (local) one
    std::array<std::int64_t, L::Q> offset_{};
    std::vector<double> outletVelocity_;
    bool forced_ = false;
    ObstacleExchange exchange_ = ObstacleExchange::Zero();
    static constexpr double zero_[3] = {0, 0, 0};
};

template <class L>
std::unique_ptr<LatticeBoltzmann> createFor(const Grid& grid, const LatticeFaces& faces,
                                            const Field<std::uint8_t>* solid,
                                            const Field<double>* distance, const LbmSettings& s,
                                            std::unique_ptr<PopulationHalo> halo = nullptr) {
    if (s.precision == Precision::float32)
        return std::make_unique<LatticeBoltzmannOf<L, float>>(grid, faces, solid, distance, s,
                                                              std::move(halo));
    return std::make_unique<LatticeBoltzmannOf<L, double>>(grid, faces, solid, distance, s,
                                                           std::move(halo));
}

} // namespace

void LatticeBoltzmann::step() {
    step([](const char*, const std::function<void()>& work) { work(); });
}

std::unique_ptr<LatticeBoltzmann> LatticeBoltzmann::create(const Grid& grid,
                                                           const LatticeFaces& faces,
                                                           const Field<std::uint8_t>* solid,
                                                           const LbmSettings& settings,
                                                           const ScalarField* solidDistance) {
    if (settings.lattice == LatticeType::D3Q27)
        return createFor<D3Q27>(grid, faces, solid, solidDistance, settings);
    return createFor<D3Q19>(grid, faces, solid, solidDistance, settings);
}

std::unique_ptr<LatticeBoltzmann> LatticeBoltzmann::create(const parallel::SlabDecomposition& slabs,
                                                           const parallel::Communicator& comm,
                                                           const LatticeFaces& faces,
                                                           const Field<std::uint8_t>* solid,
                                                           const LbmSettings& settings,
                                                           const ScalarField* solidDistance) {
    const Grid& grid = slabs.localGrid();
    if (slabs.ranks() == 1) return create(grid, faces, solid, settings, solidDistance);
    // The ranks across the slab's z faces: the neighbour slabs, and across a periodic z axis
    // the last and first ranks for each other.
    const bool periodicZ = faces[4].kind == BoundaryKind::periodic;
    const int r = slabs.rank(), n = slabs.ranks();
    HaloPeers peers;
    peers.rank[0] = r > 0 ? r - 1 : periodicZ ? n - 1 : -1;
    peers.rank[1] = r < n - 1 ? r + 1 : periodicZ ? 0 : -1;
    auto halo = std::make_unique<PopulationHalo>(comm, peers);
    // The links across the slab faces need the obstacle planes beyond them.
    std::optional<Field<std::uint8_t>> ghosted;
    if (solid) ghosted.emplace(parallel::withGhosts(*solid, 1, slabs, comm));
    const Field<std::uint8_t>* mask = ghosted ? &*ghosted : nullptr;
    std::optional<ScalarField> ghostedDistance;
    if (solidDistance)
        ghostedDistance.emplace(parallel::withGhosts(*solidDistance, 1, slabs, comm));
    const ScalarField* distance = ghostedDistance ? &*ghostedDistance : nullptr;
    if (settings.lattice == LatticeType::D3Q27)
        return createFor<D3Q27>(grid, faces, mask, distance, settings, std::move(halo));
    return createFor<D3Q19>(grid, faces, mask, distance, settings, std::move(halo));
}

} // namespace fieldkit::lbm
