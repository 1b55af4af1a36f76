#pragma once
// The world communicator of an MPI test executable (MpiTestMain.cpp starts MPI), and a scratch
// folder every rank of one run agrees on.
#include <filesystem>

#include "parallel/Communicator.hpp"

namespace fieldkit::test {

const parallel::Communicator& world();
// A fresh folder named by rank 0 and the test, removed on rank 0 before use.
std::filesystem::path sharedScratch(const std::string& name);

} // namespace fieldkit::test
