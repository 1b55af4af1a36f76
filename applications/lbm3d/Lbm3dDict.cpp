#include "Lbm3dCase.hpp"

namespace fieldkit {

DictionarySchema lbm3dDictSchema() {
    DictionarySchema s("lbm3dDict", "system/lbm3dDict", "the lattice Boltzmann solver");
    s.choice("lattice", {"D3Q19", "D3Q27"}, "D3Q19", "velocity set (METHODS 4)");
    s.choice("collision", {"bgk", "trt", "regularized", "none"}, "trt",
             "collision operator (none: free streaming, the collisionless limit)");
    s.optional<double>("trtMagic", 3.0 / 16.0,
                       "TRT magic number (tau+ - 1/2)(tau- - 1/2); 3/16 makes Poiseuille exact",
                       positive());
    s.optionalNoDefault<double>(
        "tau",
        "relaxation time; when given it fixes the step, deltaT = (tau - 1/2) dx^2/(3 nu), "
        "and controlDict's deltaT is not used (the log says so)",
        greaterThan(0.5));
    s.choice("precision", {"double", "float"}, "double", "storage precision of the populations");
    s.choice("streaming", {"twoLattice", "inPlace"}, "inPlace",
             "population storage: one buffer (in place, the AA pattern: half the memory, faster, "
             "the same results bit for bit; the default, once twoLattice), or two");
    s.choice("obstacleBoundary", {"halfwayBounceBack", "bouzidi"}, "halfwayBounceBack",
             "links into obstacles: half-way bounce-back (the wall midway between the nodes), or "
             "Bouzidi's linear interpolated bounce-back with the wall where the start time's "
             "solidDistance (setFields) crosses zero");
    s.optional<int>("diagnosticsInterval", 100,
                    "steps between rows of postProcessing/diagnostics.csv and forces.csv",
                    atLeast(1));
    s.optionalNoDefault<double>("referenceVelocity", "velocity U of the drag coefficient Cd",
                                positive());
    s.optionalNoDefault<double>("referenceArea", "area A of the drag coefficient Cd", positive());
    s.optional<bool>("writeStress", false, "write the viscous stress tensor at each write time");
    s.choice("initialisation", {"consistent", "equilibrium"}, "consistent",
             "the start from U (and p or rho): consistent adds the non-equilibrium part of "
             "U's strain rate (Chapman-Enskog), equilibrium starts at f_eq alone");
    return s;
}

} // namespace fieldkit
