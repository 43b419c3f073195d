#pragma once
// The demcal verbs. Each takes the arguments after the verb and returns the process exit code.
// Results a program reads go to stdout (JSON or CSV); what a person reads goes to stderr.
#include <string>
#include <vector>

namespace demcal::app {

using Args = std::vector<std::string>;

int simulate(const Args& args);
int models(const Args& args);
int bench(const Args& args);

}  // namespace demcal::app
