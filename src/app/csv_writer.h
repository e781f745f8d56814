#pragma once
// Trajectory output: one row per particle per recorded step, full double precision.

#include <string>

#include "a3/particle_system.h"
#include "output_file.h"

namespace a3::app {

class CsvWriter {
 public:
  /// Starts the file (a temporary until close, see io::OutputFile); throws io::OutputError
  /// naming the path and the cause.
  explicit CsvWriter(const std::string& path);

  /// Header step,t,particle,x,y,z (then vx,vy,vz for second-order systems) on the first call.
  /// Throws io::OutputError as soon as a write fails (a full disk stops the run at once).
  void write(long step, const ParticleSystem& system);
  /// Completes the file and moves it into place; throws io::OutputError if the data could not
  /// be written. Without close (an error, a signal) the path is left untouched.
  void close();

 private:
  io::OutputFile file_;
  bool headerDone_ = false;
};

}  // namespace a3::app
