#include "pressure/ObstacleForce.hpp"

#include <span>

#include "core/Loop.hpp"
#include "parallel/Halo.hpp"

namespace fieldkit::pressure {

Load obstacleLoad(const PressureDomain& domain, const VectorField& u, const ScalarField& p,
                  double rho, double nu, const Vec3& centre) {
    const Grid& g = domain.grid();
    const parallel::Communicator& comm = domain.communicator();
    // As diffuseExplicitly reads them: the faces with one ghost layer.
    const VectorField w = parallel::withGhosts(u, 1, domain.slabs(), comm);
    const auto v = w.view();
    const auto pv = p.view();
    const auto inBox = [&](const Index3& c, int d) {
        return g.periodic(d) || (c[d] >= 0 && c[d] < g.cells(d));
    };
    const auto solid = [&](const Index3& c) { return domain.solid(c); };
    const auto obstacleFace = [&](const Index3& f, int a) { return domain.obstacleFace(f, a); };
    const double volume = g.cellVolume();
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    const auto add = [&](int a, double f, const Vec3& at) {
        Vec3 F = Vec3::Zero();
        F[a] = f;
        force += F;
        moment += (at - centre).cross(F);
    };
    loopSerial(g.local(), [&](int i, int j, int k) {
        const Index3 at{i, j, k};
        if (!domain.fluid(i, j, k)) return;
        const Vec3 x = g.cellCentre(i, j, k);
        for (int a = 0; a < 3; ++a) {
            if (g.cells(a) == 1) continue;
            const double h = g.spacing(a);
            // Pressure on the solid faces of this fluid cell.
            for (const int side : {-1, 1}) {
                Index3 nb = at;
                nb[a] += side;
                if (!solid(nb)) continue;
                Vec3 face = x;
                face[a] += side * h / 2;
                add(a, side * pv(i, j, k) * volume / h, face);
            }
            // The viscous flux out of component a's face below this cell into the obstacles.
            if (nu == 0 || (!g.periodic(a) && at[a] == 0) || obstacleFace(at, a)) continue;
            Vec3 facePoint = x;
            facePoint[a] -= h / 2;
            const double here = v(i, j, k, a);
            for (int d = 0; d < 3; ++d) {
                if (g.cells(d) == 1) continue;
                const double hd = g.spacing(d);
                for (const int side : {-1, 1}) {
                    Index3 nb = at;
                    nb[d] += side;
                    if (!inBox(nb, d)) continue; // a wall's, not an obstacle's
                    Vec3 where = facePoint;
                    if (d == a) {
                        if (!obstacleFace(nb, a)) continue;
                        where[d] += side * hd; // the obstacle's face itself, u = 0
                        add(a, rho * nu * here * volume / (hd * hd), where);
                        continue;
                    }
                    Index3 nbBelow = nb;
                    nbBelow[a] -= 1;
                    const bool above = solid(nb), below = solid(nbBelow);
                    if (above && below) { // the image −u across the obstacle's face half-way
                        where[d] += side * hd / 2;
                        add(a, 2 * rho * nu * here * volume / (hd * hd), where);
                    } else if (above || below) { // an obstacle's corner face, u = 0
                        where[d] += side * hd;
                        add(a, rho * nu * here * volume / (hd * hd), where);
                    }
                }
            }
        }
    });
    double sums[6] = {force[0], force[1], force[2], moment[0], moment[1], moment[2]};
    if (comm.isParallel()) comm.sum(std::span<double>(sums));
    Load load;
    load.force = Vec3(sums[0], sums[1], sums[2]);
    load.moment = Vec3(sums[3], sums[4], sums[5]);
    return load;
}

Load obstacleFaceLoad(const PressureDomain& domain, const VectorField& faceMass,
                      const VectorField& u, double dt) {
    const Grid& g = domain.grid();
    const auto m = faceMass.view();
    const auto v = u.view();
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    loopSerial(g.local(), [&](int i, int j, int k) {
        for (int a = 0; a < 3; ++a) {
            if (g.cells(a) == 1) continue;
            const Index3 at{i, j, k};
            if (!g.periodic(a) && at[a] == 0) continue; // a wall's face
            Index3 below = at;
            below[a] -= 1;
            if (domain.kind(i, j, k) != CellKind::solid &&
                domain.kind(below[0], below[1], below[2]) != CellKind::solid)
                continue;
            Vec3 F = Vec3::Zero();
            F[a] = m(i, j, k, a) * v(i, j, k, a) / dt;
            Vec3 x = g.cellCentre(i, j, k);
            x[a] -= g.spacing(a) / 2;
            force += F;
            moment += x.cross(F);
        }
    });
    double sums[6] = {force[0], force[1], force[2], moment[0], moment[1], moment[2]};
    if (domain.communicator().isParallel()) domain.communicator().sum(std::span<double>(sums));
    Load load;
    load.force = Vec3(sums[0], sums[1], sums[2]);
    load.moment = Vec3(sums[3], sums[4], sums[5]);
    return load;
}

} // namespace fieldkit::pressure
