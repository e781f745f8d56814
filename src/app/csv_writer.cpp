#include "csv_writer.h"

#include "a3/mechanical_system.h"

namespace a3::app {

CsvWriter::CsvWriter(const std::string& path) : file_(path, "CSV file") {}

void CsvWriter::write(long step, const ParticleSystem& system) {
  std::FILE* out = file_.stream();
  const State& X = system.state();
  const bool secondOrder = system.mechanical() != nullptr;
  if (!headerDone_) {
    std::fputs(secondOrder ? "step,t,particle,x,y,z,vx,vy,vz\n" : "step,t,particle,x,y,z\n", out);
    headerDone_ = true;
  }
  const Eigen::Matrix3Xd x = system.particlePositions(X);
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    std::fprintf(out, "%ld,%.17g,%ld,%.17g,%.17g,%.17g", step, system.time(), static_cast<long>(i),
                 x(0, i), x(1, i), x(2, i));
    if (secondOrder) {
      const auto v = velocities(X).col(i);
      std::fprintf(out, ",%.17g,%.17g,%.17g", v[0], v[1], v[2]);
    }
    std::fputc('\n', out);
  }
  file_.check();
}

void CsvWriter::close() { file_.commit(); }

}  // namespace a3::app
