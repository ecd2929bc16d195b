#include "fuzz_input.h"

#include <cstdio>
#include <cstdlib>

namespace perigee::fuzz {

std::string& context()
{
    static std::string text;
    return text;
}

void fail(const std::string& what)
{
    std::fprintf(stderr, "perigee fuzz: invariant broken: %s\n  input: %s\n", what.c_str(), context().c_str());
    std::fflush(stderr);
    std::abort();
}

} // namespace perigee::fuzz
