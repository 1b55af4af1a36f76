#pragma once
// What a solver asks of the utilities that serve every solver (setFields, fieldDiagnostics,
// -help): its own dictionary, the setFieldsDict region keys it reads, its part of the start
// state. Each solver describes itself in its case library (applications/SOLVER/); the one list
// of them is applications/Registry.cpp, so that libfield names no solver.
#include <functional>
#include <string>
#include <vector>

#include "case/Case.hpp"
#include "case/Dictionary.hpp"
#include "initial/StartState.hpp"
#include "particles/Kernels.hpp"

namespace fieldkit {

class Spectral;

struct SolverApplication {
    std::string name;                 // controlDict.application
    DictionarySchema (*dictionary)(); // system/<name>Dict
    // The [region.NAME] keys beyond shape and U that its start state reads (solid, ...).
    std::vector<std::string> regionKeys;
    // setFields: the start state of a case set up for this solver (spectral: non-null on a
    // fully periodic grid).
    std::function<StartState(const Case&, const SetFieldsSpec&, Spectral*)> startState;
    // Whether startState reads the solver's dictionary (setFields lists it in -help).
    bool startStateReadsDictionary = false;
    // fieldDiagnostics: the transfer kernel of particles that carry APIC's C (empty: its
    // particles carry none).
    std::function<KernelType(const Case&)> affineKernel;
    // Whether its fields.h5 holds the vorticity omega as state (vortex3d); for the others an
    // omega dataset is a function object's derived field, which fieldDiagnostics does not read
    // (its columns come from U whatever a time holds).
    bool vorticityIsState = false;
    // Whether its velocity lives on the staggered faces (pic3d: fields.h5's Uf, with U their
    // cell means): fieldDiagnostics then reports Uf's two-point divergence and takes APIC's
    // D_p per row on the face lattices, as the solver does.
    bool staggeredVelocity = false;
};

} // namespace fieldkit
