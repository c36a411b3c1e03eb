#include "app/subcommands.h"

#include <array>

namespace vfc {

// One line per subcommand; each handler is declared next to its entry.
// (Helpers adding a subcommand: declare `int runX(std::span<const std::string_view>);` here and
// add one row to the table.)

std::span<const Subcommand> subcommands() {
    static const std::array<Subcommand, 0> table = {};
    return table;
}

}  // namespace vfc
