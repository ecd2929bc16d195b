#pragma once

// Turns a libFuzzer byte string into solver inputs. Every double is drawn one of three ways,
// chosen by a selector byte, so that the fuzzer reaches both the inside of the valid ranges
// (where the solvers do real work) and everything else:
//   - a special value: 0, -0, +-inf, NaN, the smallest denormal, DBL_MAX, the range ends and
//     values just past them;
//   - a value log-uniform (or uniform) inside [lo, hi];
//   - eight raw bytes reinterpreted as a double (any bit pattern: NaN payloads, denormals).
// Reading past the end yields zeros, so every byte string is a valid input.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace perigee::fuzz {

class FuzzInput {
public:
    FuzzInput(const std::uint8_t* data, std::size_t size) : m_data(data), m_size(size) {}

    std::size_t remaining() const { return m_size - m_pos; }

    std::uint8_t byte()
    {
        return m_pos < m_size ? m_data[m_pos++] : std::uint8_t{0};
    }

    std::uint64_t u64()
    {
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i)
            v = (v << 8) | byte();
        return v;
    }

    // A fraction in [0, 1].
    double unit() { return static_cast<double>(u64() >> 11) * 0x1.0p-53; }

    // A double meant for a parameter whose valid range is [lo, hi] (lo > 0 when logScale).
    double number(double lo, double hi, bool logScale = true)
    {
        const std::uint8_t selector = byte();
        switch (selector % 8) {
        case 0:
            return special(byte(), lo, hi);
        case 1: {
            const std::uint64_t bits = u64();
            double v;
            std::memcpy(&v, &bits, sizeof v);
            return v;
        }
        default: {
            const double f = unit();
            if (logScale && lo > 0.0)
                return lo * std::pow(hi / lo, f);
            return lo + (hi - lo) * f;
        }
        }
    }

    // An integer meant for [lo, hi]; now and then far outside it.
    int integer(int lo, int hi)
    {
        const std::uint8_t selector = byte();
        const std::uint64_t v = u64();
        switch (selector % 16) {
        case 0:
            return static_cast<int>(static_cast<std::int32_t>(v)); // anything
        case 1:
            return lo - 1;
        case 2:
            return hi + 1;
        default:
            return lo + static_cast<int>(v % static_cast<std::uint64_t>(hi - lo + 1));
        }
    }

    std::string bytes(std::size_t maxLength)
    {
        const std::size_t n = std::min<std::size_t>(byte() % (maxLength + 1), remaining());
        std::string s(reinterpret_cast<const char*>(m_data + m_pos), n);
        m_pos += n;
        return s;
    }

    static double special(std::uint8_t which, double lo, double hi)
    {
        constexpr double inf = std::numeric_limits<double>::infinity();
        switch (which % 16) {
        case 0: return 0.0;
        case 1: return -0.0;
        case 2: return inf;
        case 3: return -inf;
        case 4: return std::numeric_limits<double>::quiet_NaN();
        case 5: return std::numeric_limits<double>::denorm_min();
        case 6: return -std::numeric_limits<double>::denorm_min();
        case 7: return std::numeric_limits<double>::max();
        case 8: return std::numeric_limits<double>::min();
        case 9: return lo;
        case 10: return hi;
        case 11: return std::nextafter(lo, -inf);
        case 12: return std::nextafter(hi, inf);
        case 13: return -lo;
        case 14: return 0.5 * (lo + hi);
        default: return -1.0;
        }
    }

private:
    const std::uint8_t* m_data;
    std::size_t m_size;
    std::size_t m_pos = 0;
};

// What the current input decodes to, printed by fail() so that a finding can be reported
// (and turned into a QtTest regression) without a debugger.
std::string& context();

// A violated invariant: print what and where, then abort so that libFuzzer (or the replay
// test) records the input as a crash.
[[noreturn]] void fail(const std::string& what);

// fail(message) unless the invariant check found nothing (invariants.h returns "" when it holds).
inline void check(const std::string& message)
{
    if (!message.empty())
        fail(message);
}

} // namespace perigee::fuzz
