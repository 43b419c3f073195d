#pragma once
// Reading the value after a command-line flag, with the message every verb gives for a bad one.
#include <cstddef>
#include <string>
#include <vector>

namespace demcal::app {

// The whole number >= 1 after args[k] (`flag`), advancing k past it; InputError
// "FLAG: expected a whole number >= 1, got 'V'" for 0, a negative, a fraction or a word.
int positive_flag(const std::vector<std::string>& args, std::size_t& k, const std::string& flag);

}  // namespace demcal::app
