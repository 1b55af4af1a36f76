#include "initial/InitialCondition.hpp"

#include <array>
#include <utility>

namespace fieldkit {

namespace {
constexpr std::array<std::pair<InitialType, std::string_view>, 8> names{{
    {InitialType::uniform, "uniform"},
    {InitialType::taylorGreen2D, "taylorGreen2D"},
    {InitialType::taylorGreen3D, "taylorGreen3D"},
    {InitialType::abc, "abc"},
    {InitialType::shearLayer, "shearLayer"},
    {InitialType::vortexRing, "vortexRing"},
    {InitialType::rigidRotation, "rigidRotation"},
    {InitialType::randomSolenoidal, "randomSolenoidal"},
}};
} // namespace

std::string_view toString(InitialType type) {
    for (const auto& [t, name] : names)
        if (t == type) return name;
    return "unknown";
}

std::optional<InitialType> initialTypeFromName(std::string_view name) {
    for (const auto& [t, n] : names)
        if (n == name) return t;
    return std::nullopt;
}

} // namespace fieldkit
