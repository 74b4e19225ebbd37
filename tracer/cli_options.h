// Command-line parsing shared by `cellrt render` and `cellrt thesis`: strict numbers and the
// machine options (backend, preset, --config overrides). Every problem is a UsageError with
// one message naming the option.
#pragma once

#include <stdint.h>

#include <stdexcept>
#include <string>

#include "host/machine.h"
#include "sim/cell_config.h"
#include "tracer/image.h"
#include "tracer/shared/supersampling.h"

namespace cellrt::tracer {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Walks argv; value() takes the next word (or the part after '=' in --opt=value).
class ArgReader {
 public:
  ArgReader(int argc, char** argv, int first) : argc_(argc), argv_(argv), i_(first) {}
  // True after the last word; throws UsageError if that word was a flag given "=value".
  bool done();
  // The next word; for "--opt=value" returns "--opt" and keeps "value" for value().
  std::string next();
  std::string value(const std::string& option);
  uint32_t value_uint(const std::string& option, uint32_t lo, uint32_t hi);

 private:
  void refuse_pending() const;

  int argc_;
  char** argv_;
  int i_;
  std::string last_;  // the option next() returned last, for messages
  std::string pending_;
  bool has_pending_ = false;
};

uint32_t parse_uint(const std::string& option, const std::string& text, uint32_t lo, uint32_t hi);
uint32_t parse_accel(const std::string& text);     // "kdtree" | "none"
uint32_t parse_schedule(const std::string& text);  // "rows" | "tiles" | "dynamic" | "mailbox"
uint32_t parse_scene_dma(const std::string& text); // "list" | "gets"
host::Backend parse_backend_option(const std::string& text);
// --check: "races" (report every distinct DMA race once, with a count) | "races=error" (the
// first race stops the run).
RaceCheck parse_check(const std::string& text);
CellConfig parse_preset(const std::string& text);
PngEncoding parse_png_encoding(const std::string& text);  // "srgb" | "linear"
// --supersample: "N" (uniform N x N, 1..16) | "adaptive" | "adaptive:DEPTH,THRESHOLD"
// (corner/centre subdivision, DEPTH 0..4 levels, THRESHOLD in [0, 1]; defaults
// kAdaptiveDefaultDepth, kAdaptiveDefaultThreshold). tracer/shared/supersampling.h.
SupersampleSpec parse_supersample(const std::string& text);

}  // namespace cellrt::tracer
