#pragma once
// The derived-field function objects: from the velocity gradient ∇u (spectral on a fully
// periodic grid, as METHODS §6's vorticity; second-order central differences, one-sided at
// walls, elsewhere), at every written time into that time's fields.h5:
//   vorticity  omega = ∇ × u
//   Q          Q = ½ (|Ω|² − |S|²), S and Ω the symmetric and antisymmetric parts of ∇u
//              (Hunt, Wray & Moin 1988; Q > 0 where rotation dominates strain)
//   lambda2    the middle eigenvalue of S² + Ω² (Jeong & Hussain 1995; < 0 in a vortex core)
//   magU       |u|
#include <memory>

#include "functions/FunctionObject.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit {

// ∇u of this rank's slab of u (collective when comm is parallel): spectral derivatives when
// spectral is given (a fully periodic grid), else central differences across the slab faces.
void velocityGradient(const VectorField& u, GradientField& gradU, Spectral* spectral,
                      const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm);
// Q and λ2 of a velocity gradient (component 3 i + j = ∂u_i/∂x_j) at every cell.
void qCriterion(const GradientField& gradU, ScalarField& q);
void lambda2(const GradientField& gradU, ScalarField& l2);

class DerivedField final : public FunctionObject {
public:
    // spectral: shared by the case's derived fields, null unless the grid is fully periodic.
    DerivedField(FunctionSpec spec, Spectral* spectral, const parallel::SlabDecomposition& slabs,
                 const parallel::Communicator& comm);
    void write(const FunctionState& state, const std::string& timeName,
               io::FieldFileWriter* fields) override;
    bool writesFields() const override { return true; }
    std::string describe() const override;

private:
    Spectral* spectral_;
    const parallel::SlabDecomposition* slabs_;
    parallel::Communicator comm_;
};

} // namespace fieldkit
