#pragma once
// The schemas of the solvers' own dictionaries. They live in libfield so that every binary
// (setFields seeds particles as pic3dDict says; -help lists them) reads them the same way.
#include "case/Dictionary.hpp"

namespace fieldkit {

DictionarySchema pic3dDictSchema();    // case/Pic3dDict.cpp
DictionarySchema lbm3dDictSchema();    // case/Lbm3dDict.cpp
DictionarySchema vortex3dDictSchema(); // case/Vortex3dDict.cpp

} // namespace fieldkit
