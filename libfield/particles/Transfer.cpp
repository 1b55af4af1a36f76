#include "particles/Transfer.hpp"

namespace fieldkit {

std::string_view toString(TransferScheme scheme) {
    switch (scheme) {
    case TransferScheme::pic: return "pic";
    case TransferScheme::flip: return "flip";
    case TransferScheme::blend: return "blend";
    case TransferScheme::apic: return "apic";
    }
    return "unknown";
}

std::optional<TransferScheme> transferSchemeFromName(std::string_view name) {
    for (TransferScheme s :
         {TransferScheme::pic, TransferScheme::flip, TransferScheme::blend, TransferScheme::apic})
        if (name == toString(s)) return s;
    return std::nullopt;
}

} // namespace fieldkit
