#pragma once
// Loops shorter than this run on one thread: waking a team costs more than a few hundred
// contacts, and tiny scenes (the physics tests) would only pay for the barrier.
#include <cstdint>

namespace sandpile {
constexpr std::int64_t kMinParallelLoop = 512;
}
