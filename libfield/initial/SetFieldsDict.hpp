#pragma once
// system/setFieldsDict: the start state setFields writes, one dictionary for every solver.
//
//   [initial]
//   type = uniform | taylorGreen2D | taylorGreen3D | abc | shearLayer | vortexRing
//          | rigidRotation | randomSolenoidal              (required)
//   velocity = 0 0 0        uniform: the velocity; taylorGreen2D: added (a translating vortex)
//   U0 = 1                  taylorGreen2D/3D, shearLayer: the amplitude
//   A = 1, B = 1, C = 1     abc: the coefficients (one key per line)
//   k = 1                   abc: the mode number (wavenumber 2π k / L; ω = (2π k/L) u)
//   thickness = 0.0333333   shearLayer: tanh width as a fraction of the box height
//   perturbation = 0.05     shearLayer: cross-flow amplitude relative to U0
//   mode = 1                shearLayer: cross-flow mode number along x
//   angularVelocity = 0 0 1 rigidRotation: Ω
//   centre = (box centre)   rigidRotation: the rotation centre
//   k0 = 4                  randomSolenoidal: spectrum peak in units of 2π/L (largest edge)
//   energy = 0.5            randomSolenoidal: ½⟨|u|²⟩
//   seed = 1                randomSolenoidal: the random seed
//   seedParticles = true    seed particles everywhere unless a region says otherwise
//
//   [ring.NAME]             vortexRing: one section per ring (several: leapfrogging)
//   radius = (smallest box edge / 8), delta = (radius / 4): the Gaussian core
//   ω = Γ/(π δ²) exp(−r²/δ²) (METHODS §7; δ, not σ = δ/√2), circulation = 1 (Γ),
//   centre = (box centre), axis = 0 0 1 (the ring's normal; it moves along it for Γ > 0)
//
//   [region.NAME]           zero or more, applied in file order (a later one wins)
//   shape = box | sphere | cylinder | stl                 (required)
//   min, max                box: the corners (a cell is inside when its centre is)
//   centre, radius          sphere; cylinder: its mid-point and radius
//   axis, length            cylinder: its direction; infinite along it without length
//   file                    stl: a closed surface, ASCII or binary STL, relative to the case
//                           (e.g. constant/geometry/body.stl); inside where its signed
//                           distance (VTK, exact to the triangles) is negative
//   scale = 1, rotate = 0 0 0 (degrees about x, then y, then z), translate = 0 0 0:
//                           stl: its placement, in that order
//   U = ...                 the velocity inside
//   solid = true|false      obstacle cells (U = 0 there)
//   seedParticles = true|false   whether particles are seeded inside
//
// Which solver reads solid and seedParticles is its case library's to say (applications/);
// setFields warns where the case's application reads neither.
//
// Every key of [initial] but type is optional; a key that belongs to another type, or to
// another shape, is an error naming the file and key, as are unknown keys and sections.
#include <filesystem>
#include <string>
#include <vector>

#include "case/Case.hpp"
#include "case/Dictionary.hpp"
#include "initial/StartState.hpp"

namespace fieldkit {

// The schema for the [ring.NAME] and [region.NAME] sections named (for -help: {"NAME"}).
DictionarySchema setFieldsDictSchema(const std::vector<std::string>& rings = {"NAME"},
                                     const std::vector<std::string>& regions = {"NAME"});

struct SetFieldsDict {
    SetFieldsSpec spec;
    std::filesystem::path file;
    std::vector<std::string> warnings; // for the log: what is legal but probably unintended
};

// Reads and checks system/setFieldsDict of the case (InputError naming file and key).
SetFieldsDict readSetFieldsDict(const Case& c);

} // namespace fieldkit
