#pragma once
// Particles as arrays of each quantity (structure of arrays). Position, velocity and mass are
// always present; the APIC affine matrix C (row-major 3x3) and the vortex circulation alpha
// only when enabled.
#include <array>
#include <cstddef>
#include <vector>

#include "core/Grid.hpp"
#include "core/Vec3.hpp"

namespace fieldkit {

class ParticleSet {
public:
    std::array<std::vector<double>, 3> x; // position
    std::array<std::vector<double>, 3> v; // velocity
    std::vector<double> mass;
    std::array<std::vector<double>, 9> C;     // affine matrix C(r, c) = C[3 r + c], optional
    std::array<std::vector<double>, 3> alpha; // vector circulation, optional

    std::size_t size() const { return mass.size(); }
    bool hasAffine() const { return affine_; }
    bool hasCirculation() const { return circulation_; }

    void enableAffine();
    void enableCirculation();
    void resize(std::size_t n);
    void reserve(std::size_t n);
    void push_back(const Vec3& position, const Vec3& velocity, double m);

    Vec3 position(std::size_t p) const { return {x[0][p], x[1][p], x[2][p]}; }
    Vec3 velocity(std::size_t p) const { return {v[0][p], v[1][p], v[2][p]}; }
    Mat3 affine(std::size_t p) const;
    void setPosition(std::size_t p, const Vec3& q) {
        x[0][p] = q[0];
        x[1][p] = q[1];
        x[2][p] = q[2];
    }
    void setVelocity(std::size_t p, const Vec3& u) {
        v[0][p] = u[0];
        v[1][p] = u[1];
        v[2][p] = u[2];
    }
    void setAffine(std::size_t p, const Mat3& m);

    // Wraps every position into the box along periodic axes (used during a run only).
    void wrapPeriodic(const Grid& grid);
    // Brings positions beyond a wall (a non-periodic axis) back into the box by reflecting them
    // across the wall, and holds them inside it: no particle leaves through a wall.
    void reflectAtWalls(const Grid& grid);

private:
    bool affine_ = false;
    bool circulation_ = false;
};

} // namespace fieldkit
