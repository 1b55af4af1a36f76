#include "functions/DerivedFields.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <utility>

#include "core/Loop.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "parallel/Halo.hpp"

namespace fieldkit {

namespace {

Mat3 gradientAt(const FieldView<const double>& g, int i, int j, int k) {
    Mat3 G;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) G(r, c) = g(i, j, k, 3 * r + c);
    return G;
}

// The symmetric (strain rate) and antisymmetric (rotation) parts of a velocity gradient.
std::pair<Mat3, Mat3> strainAndRotation(const Mat3& G) {
    return {0.5 * (G + G.transpose()), 0.5 * (G - G.transpose())};
}

} // namespace

void velocityGradient(const VectorField& u, GradientField& gradU, Spectral* spectral,
                      const parallel::SlabDecomposition& slabs,
                      const parallel::Communicator& comm) {
    if (!spectral) {
        // Two ghost planes: the one-sided differences at a z wall reach two planes in.
        const parallel::GhostedField<double> ghosted(u, 2, slabs, comm);
        centralGradient(ghosted.field(), gradU);
        return;
    }
    ScalarField component(u.grid(), 1);
    VectorField gradient(u.grid(), 3);
    const auto in = u.view();
    auto c1 = component.view();
    auto out = gradU.view();
    for (int c = 0; c < 3; ++c) {
        parallelFor(u.interior(), [&](int i, int j, int k) { c1(i, j, k) = in(i, j, k, c); });
        spectral->gradient(component, gradient);
        const auto d = gradient.view();
        parallelFor(u.interior(), [&](int i, int j, int k) {
            for (int a = 0; a < 3; ++a) out(i, j, k, 3 * c + a) = d(i, j, k, a);
        });
    }
}

void qCriterion(const GradientField& gradU, ScalarField& q) {
    const auto g = gradU.view();
    auto out = q.view();
    parallelFor(gradU.interior(), [&](int i, int j, int k) {
        const auto [S, W] = strainAndRotation(gradientAt(g, i, j, k));
        out(i, j, k) = 0.5 * (W.squaredNorm() - S.squaredNorm());
    });
}

void lambda2(const GradientField& gradU, ScalarField& l2) {
    const auto g = gradU.view();
    auto out = l2.view();
    parallelFor(gradU.interior(), [&](int i, int j, int k) {
        const auto [S, W] = strainAndRotation(gradientAt(g, i, j, k));
        const Mat3 M = S * S + W * W;
        Eigen::SelfAdjointEigenSolver<Mat3> eigen;
        eigen.computeDirect(M, Eigen::EigenvaluesOnly);
        out(i, j, k) = eigen.eigenvalues()[1]; // ascending
    });
}

DerivedField::DerivedField(FunctionSpec spec, Spectral* spectral,
                           const parallel::SlabDecomposition& slabs,
                           const parallel::Communicator& comm)
    : FunctionObject(std::move(spec)), spectral_(spectral), slabs_(&slabs), comm_(comm) {}

void DerivedField::write(const FunctionState& state, const std::string&,
                         io::FieldFileWriter* fields) {
    const VectorField& U = *state.fields("U");
    const Grid& g = U.grid();
    const std::string name = derivedFieldName(spec().type);
    if (spec().type == FunctionType::magU) {
        ScalarField mag(g, 1, 0, name);
        const auto u = U.view();
        auto m = mag.view();
        parallelFor(U.interior(), [&](int i, int j, int k) {
            m(i, j, k) = std::sqrt(u(i, j, k, 0) * u(i, j, k, 0) + u(i, j, k, 1) * u(i, j, k, 1) +
                                   u(i, j, k, 2) * u(i, j, k, 2));
        });
        fields->write(name, mag);
        return;
    }
    GradientField gradU = makeGradientField(g);
    velocityGradient(U, gradU, spectral_, *slabs_, comm_);
    if (spec().type == FunctionType::vorticity) {
        VectorField omega(g, 3, 0, name);
        vorticityFromGradient(gradU, omega);
        fields->write(name, omega);
        return;
    }
    ScalarField out(g, 1, 0, name);
    if (spec().type == FunctionType::Q)
        qCriterion(gradU, out);
    else
        lambda2(gradU, out);
    fields->write(name, out);
}

std::string DerivedField::describe() const {
    std::string text = spec().typeName + " " + spec().name + ": " + derivedFieldName(spec().type) +
                       " into fields.h5 at each write";
    if (spec().type == FunctionType::magU) return text;
    return text +
           (spectral_ ? " (spectral derivatives)" : " (central differences, one-sided at walls)");
}

} // namespace fieldkit
