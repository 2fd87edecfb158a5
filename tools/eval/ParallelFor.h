// Runs the trials of an evaluation in parallel: body(i) once for every i in [0, count), on up to
// `threads` threads (the calling one among them). The first exception stops the handing out of
// further indices and is rethrown by parallelFor once every thread has finished.
#ifndef VRDUINO_EVAL_PARALLEL_FOR_H
#define VRDUINO_EVAL_PARALLEL_FOR_H

#include <cstddef>
#include <functional>

namespace vreval {

void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& body);

}  // namespace vreval

#endif
