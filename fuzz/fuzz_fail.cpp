#include "fuzz_input.h"

#include <cstdio>
#include <cstdlib>

namespace perigee::fuzz {

void fail(const std::string& what)
{
    std::fprintf(stderr, "perigee fuzz: invariant broken: %s\n", what.c_str());
    std::fflush(stderr);
    std::abort();
}

} // namespace perigee::fuzz
