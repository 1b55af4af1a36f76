#pragma once
// Particles follow the slabs: after they move, each goes to the rank whose slab holds it.
#include <cstddef>

#include "core/ParticleSet.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"

namespace fieldkit::parallel {

// Sends each particle to the rank whose slab holds it (SlabDecomposition::ownerOf; wrap the
// positions into the box first). Every array moves (x, v, mass, and C / alpha when enabled).
// Kept particles stay first, in their order, then the arrivals by source rank, each source's in
// its order, so the result depends on the rank count only. Serial stand-in: nothing happens.
// Returns how many particles left this rank.
std::size_t migrateParticles(ParticleSet& p, const SlabDecomposition& slabs,
                             const Communicator& comm);

} // namespace fieldkit::parallel
