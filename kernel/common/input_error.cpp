// InputError is header-only; this unit keeps the kernel library non-empty from its first commit.
#include "kernel/common/input_error.hpp"
