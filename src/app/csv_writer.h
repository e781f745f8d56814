#pragma once
// Trajectory output: one row per particle per recorded step, full double precision.

#include <cstdio>
#include <string>

#include "a3/particle_system.h"

namespace a3::app {

class CsvWriter {
 public:
  /// Opens path for writing; throws std::runtime_error naming the path and the cause.
  explicit CsvWriter(const std::string& path);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Header step,t,particle,x,y,z (then vx,vy,vz for second-order systems) on the first call.
  void write(long step, const ParticleSystem& system);
  /// Flushes and closes; throws std::runtime_error if the data could not be written.
  void close();

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  bool headerDone_ = false;
};

}  // namespace a3::app
