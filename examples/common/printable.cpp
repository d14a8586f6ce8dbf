// SPDX-License-Identifier: MIT
#include "printable.hpp"

#include "swarmbot/experiment/printable_text.hpp"

namespace swarmbot::programs {

std::string printable(std::string_view text) { return experiment::printable_text(text); }

std::string quoted(std::string_view text) { return experiment::quoted_text(text); }

}  // namespace swarmbot::programs
