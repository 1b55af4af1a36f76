#pragma once
// The PNG plots of plotDiagnostics and plotSlice, drawn by gnuplot (Debian's gnuplot-nox): a
// script is written to a temporary file and gnuplot runs it; every PNG it draws goes to a hidden
// temporary first and is renamed into place only when gnuplot succeeded.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fieldkit {

class GnuplotScript {
public:
    // Starts with the terminal: pngcairo where this gnuplot has it, else png (libgd).
    GnuplotScript(int width, int height);

    GnuplotScript& operator<<(std::string_view text);
    // `$name << EOD` with one line per row (values %.17g, NaN for a missing one), then EOD.
    void datablock(const std::string& name, const std::vector<std::vector<double>>& rows,
                   const std::vector<std::size_t>& blankLinesBefore = {});
    // `set output` for `png`; the file appears there after run().
    void output(const std::filesystem::path& png);

    // Runs gnuplot on the script; RunError when gnuplot is missing or fails (its messages go to
    // stderr). The outputs are then in place.
    void run() const;

    const std::string& text() const { return script_; }

private:
    std::string script_;
    std::vector<std::filesystem::path> outputs_;
};

// A gnuplot string literal of `text` (single-quoted, quotes doubled).
std::string gnuplotQuote(std::string_view text);

} // namespace fieldkit
