#include "output/Gnuplot.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/Temporaries.hpp"

extern char** environ;

namespace fieldkit {

namespace fs = std::filesystem;

std::string gnuplotQuote(std::string_view text) {
    std::string out = "'";
    for (char ch : text) {
        if (ch == '\'') out += '\'';
        out += ch;
    }
    return out + "'";
}

GnuplotScript::GnuplotScript(int width, int height) {
    const std::string size = std::to_string(width) + "," + std::to_string(height);
    script_ = "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
              "  set terminal pngcairo size " +
              size +
              " enhanced font 'sans,10'\n"
              "} else {\n"
              "  set terminal png size " +
              size +
              "\n"
              "}\n"
              "set datafile missing 'NaN'\n";
}

GnuplotScript& GnuplotScript::operator<<(std::string_view text) {
    script_ += text;
    return *this;
}

void GnuplotScript::datablock(const std::string& name, const std::vector<std::vector<double>>& rows,
                              const std::vector<std::size_t>& blankLinesBefore) {
    script_ += "$" + name + " << EOD\n";
    std::size_t nextBlank = 0;
    char buf[32];
    for (std::size_t r = 0; r < rows.size(); ++r) {
        if (nextBlank < blankLinesBefore.size() && blankLinesBefore[nextBlank] == r) {
            script_ += "\n";
            ++nextBlank;
        }
        for (std::size_t c = 0; c < rows[r].size(); ++c) {
            const double v = rows[r][c];
            if (std::isfinite(v))
                std::snprintf(buf, sizeof buf, "%.17g", v);
            else
                std::snprintf(buf, sizeof buf, "NaN");
            if (c) script_ += ' ';
            script_ += buf;
        }
        script_ += "\n";
    }
    script_ += "EOD\n";
}

void GnuplotScript::output(const fs::path& png) {
    outputs_.push_back(png);
    script_ += "set output " + gnuplotQuote(io::temporaryFor(png).string()) + "\n";
}

void GnuplotScript::run() const {
    std::vector<std::unique_ptr<io::LiveTemporary>> temporaries;
    for (const auto& png : outputs_)
        temporaries.push_back(std::make_unique<io::LiveTemporary>(io::temporaryFor(png)));
    const auto scriptPath =
        fs::temp_directory_path() / ("fieldkit_gnuplot_" + std::to_string(::getpid()) + ".gp");
    io::atomicWriteFile(scriptPath, script_ + "unset output\n");

    const std::string program = "gnuplot";
    const std::string file = scriptPath.string();
    char* argv[] = {const_cast<char*>(program.c_str()), const_cast<char*>(file.c_str()), nullptr};
    pid_t pid = 0;
    const int spawned = posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv, environ);
    int status = 0;
    if (spawned == 0) waitpid(pid, &status, 0);
    std::error_code ignored;
    fs::remove(scriptPath, ignored);
    auto cleanUp = [&] {
        for (const auto& t : temporaries) fs::remove(t->path(), ignored);
    };
    if (spawned != 0) {
        cleanUp();
        throw RunError("gnuplot: cannot run it (" + std::string(std::strerror(spawned)) +
                       "); install gnuplot-nox");
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        cleanUp();
        throw RunError("gnuplot failed (exit status " +
                       std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ") drawing " +
                       outputs_.front().string());
    }
    for (std::size_t n = 0; n < outputs_.size(); ++n) {
        if (!fs::exists(temporaries[n]->path()) || fs::file_size(temporaries[n]->path()) == 0) {
            cleanUp();
            throw RunError("gnuplot wrote nothing for " + outputs_[n].string());
        }
        fs::rename(temporaries[n]->path(), outputs_[n]);
    }
}

} // namespace fieldkit
