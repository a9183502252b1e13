#pragma once
// Loops shorter than this run on one thread: waking a team costs more than the work of about a
// hundred rows, and tiny scenes (the physics tests) would only pay for the barrier. 128 rather than
// 512 lets the ~420-sphere heap left after the discharge use the team (docs/PERFORMANCE.md,
// "Optimisations tried").
#include <cstdint>

namespace sandpile {
constexpr std::int64_t kMinParallelLoop = 128;
}
