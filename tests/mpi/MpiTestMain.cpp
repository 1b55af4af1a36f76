// main() of the MPI tests: MPI for the whole run, results printed by rank 0 only (every rank
// still fails the run through its exit status, which mpirun passes on).
#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>
#include <string>
#include <vector>

#include "MpiTest.hpp"
#include "parallel/MpiSession.hpp"
#include "spectral/FftwMpi.hpp"

namespace fieldkit::test {

namespace {
parallel::MpiSession* session = nullptr;
std::vector<std::filesystem::path> scratchFolders; // rank 0's, removed at the end
} // namespace

const parallel::Communicator& world() { return session->communicator(); }

std::filesystem::path sharedScratch(const std::string& name) {
    std::string dir;
    if (world().isRoot()) {
        dir = (std::filesystem::temp_directory_path() /
               ("fieldkit_mpi_" + std::to_string(::getpid()) + "_" + name))
                  .string();
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        scratchFolders.emplace_back(dir);
    }
    world().broadcast(dir);
    world().barrier();
    return dir;
}

} // namespace fieldkit::test

int main(int argc, char** argv) {
    auto session = std::make_unique<fieldkit::parallel::MpiSession>(argc, argv, true);
    const fieldkit::fftw::MpiSession fftwMpi(session->communicator());
    fieldkit::test::session = session.get();
    ::testing::InitGoogleTest(&argc, argv);
    if (!session->communicator().isRoot()) {
        auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
        delete listeners.Release(listeners.default_result_printer());
    }
    const int failed = RUN_ALL_TESTS();
    session->communicator().barrier();
    for (const auto& dir : fieldkit::test::scratchFolders) std::filesystem::remove_all(dir);
    // A rank that failed says so, even when rank 0 passed.
    if (failed && !session->communicator().isRoot())
        std::fprintf(stderr, "rank %d: tests failed\n", session->communicator().rank());
    return failed;
}
