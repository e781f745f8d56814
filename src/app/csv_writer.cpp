#include "csv_writer.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "a3/mechanical_system.h"

namespace a3::app {

CsvWriter::CsvWriter(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
  if (!file_)
    throw std::runtime_error("cannot write CSV file '" + path + "': " + std::strerror(errno));
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::write(long step, const ParticleSystem& system) {
  const State& X = system.state();
  const bool secondOrder = dynamic_cast<const MechanicalSystem*>(&system) != nullptr;
  if (!headerDone_) {
    std::fputs(secondOrder ? "step,t,particle,x,y,z,vx,vy,vz\n" : "step,t,particle,x,y,z\n",
               file_);
    headerDone_ = true;
  }
  const Eigen::Matrix3Xd x = system.particlePositions(X);
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    std::fprintf(file_, "%ld,%.17g,%ld,%.17g,%.17g,%.17g", step, system.time(),
                 static_cast<long>(i), x(0, i), x(1, i), x(2, i));
    if (secondOrder) {
      const auto v = velocities(X).col(i);
      std::fprintf(file_, ",%.17g,%.17g,%.17g", v[0], v[1], v[2]);
    }
    std::fputc('\n', file_);
  }
}

void CsvWriter::close() {
  if (!file_) return;
  const bool failed = std::ferror(file_) != 0;
  const bool closeFailed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed || closeFailed) throw std::runtime_error("could not write CSV file '" + path_ + "'");
}

}  // namespace a3::app
