#include "lbm/BoundaryLinks.hpp"

namespace fieldkit::lbm {

namespace {

bool isSolid(const Field<std::uint8_t>* solid, int i, int j, int k) {
    return solid && (*solid)(i, j, k) != 0;
}

// The face a coordinate leaves through along an axis (-1: inside).
int faceCrossed(int axis, int x, int n) { return x < 0 ? 2 * axis : x >= n ? 2 * axis + 1 : -1; }

bool moving(BoundaryKind k) { return k == BoundaryKind::movingWall || k == BoundaryKind::inlet; }

// The fraction of the link from a fluid node (signed distance d_fluid) to a solid one (d_solid)
// at which the distance crosses zero, linearly; ½ where the two disagree with the mask.
double wallFraction(double dFluid, double dSolid) {
    if (!(dFluid > 0) || !(dSolid <= 0)) return 0.5;
    return dFluid / (dFluid - dSolid);
}

} // namespace

BoundaryLinks buildBoundaryLinks(const LatticeInfo& lattice, const Layout& layout,
                                 const LatticeFaces& faces, const Field<std::uint8_t>* solid,
                                 LinkStep step) {
    return buildBoundaryLinks(lattice, layout, faces, solid, step,
                              SlabFrame{layout.cells, 0, {false, false}});
}

BoundaryLinks buildBoundaryLinks(const LatticeInfo& lattice, const Layout& layout,
                                 const LatticeFaces& faces, const Field<std::uint8_t>* solid,
                                 LinkStep step, const SlabFrame& frame,
                                 const Field<double>* distance) {
    const bool local = step == LinkStep::afterLocal;
    BoundaryLinks links;
    const Index3 n = frame.cells;
    const int z0 = frame.z0, planes = layout.cells[2];
    // Whether node t (z global, at most one plane beyond the slab) is a fluid node whose slots
    // the link passes can read: inside, across periodic faces (wrapped) or across a halo face
    // (the mask's ghost plane), not beyond a wall, inlet or outlet.
    const auto fluidAt = [&](Index3 t) {
        const int kl = t[2] - z0;
        const int side = kl < 0 ? 0 : kl >= planes ? 1 : -1;
        const bool halo = side >= 0 && frame.halo[std::size_t(side)];
        for (int a = 0; a < 3; ++a) {
            if ((a == 2 && halo) || (t[a] >= 0 && t[a] < n[a])) continue;
            if (faces[std::size_t(faceCrossed(a, t[a], n[a]))].kind != BoundaryKind::periodic)
                return false;
            t[a] = (t[a] + n[a]) % n[a];
        }
        return !isSolid(solid, t[0], t[1], t[2]);
    };
    for (int k = 0; k < planes; ++k)
        for (int j = 0; j < n[1]; ++j) {
            int i = 0;
            while (i < n[0]) {
                while (i < n[0] && isSolid(solid, i, j, z0 + k)) ++i;
                const int first = i;
                while (i < n[0] && !isSolid(solid, i, j, z0 + k)) ++i;
                if (i > first) links.spans.push_back({layout.node(first, j, k), i - first});
            }
        }

    for (int k = 0; k < planes; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                if (isSolid(solid, i, j, z0 + k)) continue;
                const std::int64_t node = layout.node(i, j, k);
                for (int q = 1; q < lattice.Q; ++q) {
                    const auto& c = lattice.c[q];
                    const Index3 t{i + c[0], j + c[1], z0 + k + c[2]};
                    // After a push f_q*(x_b) is in the slot (x_b + c_q, q) and f_q̄(x_b, t + 1)
                    // is read from (x_b, q̄); after a local (AA even) sweep f_q*(x_b) is in
                    // (x_b, q̄) and the odd sweep reads f_q̄(x_b, t + 1) from (x_b + c_q, q).
                    const std::int64_t ghost = q * layout.stride + node + layout.shift(c);
                    const std::int64_t own = opposite(q) * layout.stride + node;
                    const std::int64_t from = local ? own : ghost, to = local ? ghost : own;
                    // The slab face this link crosses into another rank's slab (-1: none).
                    const int side = k + c[2] < 0 ? 0 : k + c[2] >= planes ? 1 : -1;
                    const bool halo = side >= 0 && frame.halo[std::size_t(side)];
                    // The faces this link leaves through, and what they make of it.
                    bool wall = false, outlet = true, periodicOnly = false;
                    const LatticeFace* mover = nullptr;
                    Index3 image = t;
                    for (int a = 0; a < 3; ++a) {
                        if (a == 2 && halo) continue; // z unwrapped: the solid mask's ghost plane
                        const int f = faceCrossed(a, t[a], n[a]);
                        if (f < 0) continue;
                        const LatticeFace& face = faces[std::size_t(f)];
                        if (face.kind == BoundaryKind::periodic) {
                            image[a] = (t[a] + n[a]) % n[a];
                            periodicOnly = true;
                            continue;
                        }
                        wall = true;
                        if (face.kind != BoundaryKind::outlet) outlet = false;
                        if (!mover && moving(face.kind)) mover = &face;
                    }
                    if (wall && outlet) {
                        double density = 0;
                        int count = 0;
                        for (int a = 0; a < 3; ++a) {
                            const int f = faceCrossed(a, t[a], n[a]);
                            if (f >= 0 && faces[std::size_t(f)].kind == BoundaryKind::outlet) {
                                density += faces[std::size_t(f)].density;
                                ++count;
                            }
                        }
                        links.outlets.push_back({from, to, node, q, density / count});
                    } else if (wall) {
                        double add = 0;
                        if (mover) {
                            const double cu = c[0] * mover->velocity[0] +
                                              c[1] * mover->velocity[1] + c[2] * mover->velocity[2];
                            add = -2.0 * lattice.w[q] * cu / cs2;
                        }
                        links.copies.push_back({from, to, add});
                    } else if (isSolid(solid, image[0], image[1], image[2])) {
                        SolidLink link{from, to, q};
                        const Vec3 cq(c[0], c[1], c[2]);
                        link.point = Vec3(i, j, z0 + k) + 0.5 * cq;
                        if (distance) {
                            const double delta =
                                wallFraction((*distance)(i, j, z0 + k),
                                             (*distance)(image[0], image[1], image[2]));
                            link.point = Vec3(i, j, z0 + k) + delta * cq;
                            // f_q̄*(x_b) and f_q*(x_b − c_q): after a push in (x_b − c_q, q̄) and
                            // (x_b, q); after a local sweep the other way round.
                            const std::int64_t behind = own - layout.shift(c);
                            const std::int64_t self = q * layout.stride + node;
                            if (delta >= 0.5) {
                                link.a = 1 / (2 * delta);
                                link.other = local ? self : behind;
                            } else if (fluidAt({i - c[0], j - c[1], z0 + k - c[2]})) {
                                link.a = 2 * delta;
                                link.other = local ? behind : self;
                            }
                        }
                        links.solids.push_back(link);
                    } else if (halo) {
                        links.haloSend[std::size_t(side)].push_back(from);
                    } else if (periodicOnly) {
                        // The image y reads f_q(y, t + 1) = f_q*(x_b) from (y, q) after a push,
                        // from (y − c_q, q̄), a ghost, after a local sweep.
                        const std::int64_t y = layout.node(image[0], image[1], image[2] - z0);
                        if (local)
                            links.copies.push_back(
                                {own, opposite(q) * layout.stride + y - layout.shift(c), 0.0});
                        else
                            links.copies.push_back({ghost, q * layout.stride + y, 0.0});
                    }
                }
            }

    // What the neighbour's boundary plane (this slab's ghost plane) sends: its fluid nodes'
    // links into this slab, in its order (j, i, q), classified as it classifies them.
    for (int side = 0; side < 2; ++side) {
        if (!frame.halo[std::size_t(side)]) continue;
        const int zg = side == 0 ? z0 - 1 : z0 + planes; // unwrapped
        const int inward = side == 0 ? 1 : -1;
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                if (isSolid(solid, i, j, zg)) continue;
                for (int q = 1; q < lattice.Q; ++q) {
                    const auto& c = lattice.c[q];
                    if (c[2] != inward) continue;
                    Index3 image{i + c[0], j + c[1], zg + c[2]};
                    bool wall = false;
                    for (int a = 0; a < 2; ++a) {
                        const int f = faceCrossed(a, image[a], n[a]);
                        if (f < 0) continue;
                        if (faces[std::size_t(f)].kind != BoundaryKind::periodic) wall = true;
                        image[a] = (image[a] + n[a]) % n[a];
                    }
                    if (wall || isSolid(solid, image[0], image[1], image[2])) continue;
                    const std::int64_t y = layout.node(image[0], image[1], image[2] - z0);
                    links.haloReceive[std::size_t(side)].push_back(
                        local ? opposite(q) * layout.stride + y - layout.shift(c)
                              : q * layout.stride + y);
                }
            }
    }
    return links;
}

} // namespace fieldkit::lbm
