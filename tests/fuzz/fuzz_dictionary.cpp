// libFuzzer target: Dictionary::read on any bytes as system/controlDict, with controlDict's
// schema. An InputError is the expected answer to bad input; anything else (another exception,
// a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "case/Case.hpp"
#include "case/Dictionary.hpp"

namespace {

const std::filesystem::path& caseDir() {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() /
                 ("fuzz_dictionary." + std::to_string(::getpid()));
        std::filesystem::create_directories(d / "system");
        return d;
    }();
    return dir;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const fieldkit::DictionarySchema schema =
        fieldkit::controlDictSchema({"pic3d", "lbm3d", "vortex3d"});
    {
        std::ofstream out(caseDir() / "system/controlDict", std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    try {
        const auto dict = fieldkit::Dictionary::read(caseDir(), schema);
        (void)dict.get<double>("endTime");
        (void)dict.get<std::string>("startFrom");
        (void)dict.find<double>("maxCo");
        (void)dict.error("deltaT", "a test message").what();
    } catch (const fieldkit::InputError& e) {
        (void)e.what();
    }
    return 0;
}
