// libFuzzer target: io::FieldFileReader on any bytes as fields.h5 of an 8 x 8 x 8 grid, reading
// every dataset it lists in the shapes the solvers ask for. An InputError is the expected answer
// to a damaged file; anything else (another exception, a crash, a sanitizer report) is a finding,
// or, inside libhdf5 itself, a libhdf5 bug recorded in docs/RELIABILITY.md.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/Error.hpp"
#include "core/Field.hpp"
#include "io/FieldFile.hpp"

namespace {

template <class F>
void attempt(F&& f) { // each read on its own: a wrong shape for one must not hide the others
    try {
        f();
    } catch (const fieldkit::InputError&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace fieldkit;
    static const auto path = std::filesystem::temp_directory_path() /
                             ("fuzz_field_file." + std::to_string(::getpid()) + ".h5");
    static const Grid grid({8, 8, 8}, Vec3::Zero(), Vec3::Ones());
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    try {
        const io::FieldFileReader reader(path, grid);
        Field<double> scalar(grid, 1), vector(grid, 3), populations(grid, 19);
        Field<std::uint8_t> mask(grid, 1);
        for (const auto& name : reader.datasets()) {
            attempt([&] { (void)reader.info(name); });
            attempt([&] { reader.read(name, scalar); });
            attempt([&] { reader.read(name, vector); });
            attempt([&] { reader.read(name, mask); });
            attempt([&] { reader.readComponentMajor(name, populations); });
        }
        if (reader.hasAttribute("time")) (void)reader.attribute<double>("time");
    } catch (const InputError&) {
    }
    return 0;
}
