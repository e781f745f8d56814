#include "a3/time_stepper.h"

#include <cstdio>

namespace a3 {

std::string StepStats::message() const {
  if (!why) return {};
  char buf[256];
  std::snprintf(buf, sizeof buf, why, whyValues[0], whyValues[1], whyValues[2]);
  return buf;
}

}  // namespace a3
