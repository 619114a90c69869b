#include "telemetry/qp_dump.h"

#include "telemetry/csv_writer.h"

#include <cerrno>
#include <cstring>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace telemetry {
namespace {

void vec(std::FILE* f, const Eigen::Ref<const Eigen::VectorXd>& v) {
  for (Eigen::Index k = 0; k < v.size(); ++k) std::fprintf(f, "%s%.17g", k ? " " : "", v[k]);
  std::fputc('\n', f);
}
void mat(std::FILE* f, const Eigen::MatrixXd& m) {
  for (Eigen::Index r = 0; r < m.rows(); ++r) vec(f, m.row(r).transpose());
}
bool word(std::FILE* f, const char* expect) {
  char buf[64];
  return std::fscanf(f, "%63s", buf) == 1 && std::strcmp(buf, expect) == 0;
}
bool num(std::FILE* f, double& v) {
  char buf[64];
  if (std::fscanf(f, "%63s", buf) != 1) return false;
  v = std::strtod(buf, nullptr);  // reads inf and -inf too
  return true;
}
bool readMat(std::FILE* f, Eigen::MatrixXd& m) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      if (!num(f, m(r, c))) return false;
  return true;
}
bool readVec(std::FILE* f, Eigen::VectorXd& v) {
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (!num(f, v[k])) return false;
  return true;
}

}  // namespace

QpDump::~QpDump() {
  if (f_) std::fclose(f_);
}

void QpDump::close() { closeChecked(f_, path_); }

void QpDump::open(const std::string& path) {
  path_ = path;
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(path + ": cannot open for writing");
  std::fprintf(f_, "# walksim translation QPs: see telemetry/qp_dump.h for the format\n");
}

void QpDump::write(int index, double t, const walker::QpProblem& qp, const walker::QpResult& r) {
  if (!f_) return;
  std::fprintf(f_, "qp %d t %.17g n %d meq %d mA %d bounds %d\n", index, t, qp.n(), qp.meq(), qp.mA(),
               qp.hasBounds() ? 1 : 0);
  std::fprintf(f_, "Q\n");
  mat(f_, qp.Q);
  std::fprintf(f_, "p\n");
  vec(f_, qp.p);
  std::fprintf(f_, "Aeq\n");
  mat(f_, qp.Aeq);
  std::fprintf(f_, "beq\n");
  vec(f_, qp.beq);
  std::fprintf(f_, "A\n");
  mat(f_, qp.A);
  std::fprintf(f_, "lA\n");
  vec(f_, qp.lA);
  std::fprintf(f_, "uA\n");
  vec(f_, qp.uA);
  if (qp.hasBounds()) {
    std::fprintf(f_, "lb\n");
    vec(f_, qp.lb);
    std::fprintf(f_, "ub\n");
    vec(f_, qp.ub);
  }
  std::fprintf(f_, "status %s iterations %d\nx\n", walker::toString(r.status), r.iterations);
  vec(f_, r.x);
  std::fprintf(f_, "active");
  for (int id : r.active) std::fprintf(f_, " %d", id);
  std::fprintf(f_, "\nend\n");
}

bool readQpBlock(std::FILE* f, walker::QpProblem& qp, walker::QpResult& r, double& t) {
  char buf[256];
  // skip comment lines
  long pos = std::ftell(f);
  while (std::fgets(buf, sizeof buf, f)) {
    if (buf[0] != '#') {
      std::fseek(f, pos, SEEK_SET);
      break;
    }
    pos = std::ftell(f);
  }
  int index, n, meq, mA, bounds;
  if (std::fscanf(f, " qp %d t %lf n %d meq %d mA %d bounds %d", &index, &t, &n, &meq, &mA, &bounds) != 6)
    return false;
  qp.resize(n, meq, mA, bounds != 0);
  if (!word(f, "Q") || !readMat(f, qp.Q) || !word(f, "p") || !readVec(f, qp.p)) return false;
  if (!word(f, "Aeq") || !readMat(f, qp.Aeq) || !word(f, "beq") || !readVec(f, qp.beq)) return false;
  if (!word(f, "A") || !readMat(f, qp.A) || !word(f, "lA") || !readVec(f, qp.lA) || !word(f, "uA") ||
      !readVec(f, qp.uA))
    return false;
  if (bounds && (!word(f, "lb") || !readVec(f, qp.lb) || !word(f, "ub") || !readVec(f, qp.ub))) return false;
  char status[64];
  if (std::fscanf(f, " status %63s iterations %d", status, &r.iterations) != 2) return false;
  r.status = std::strcmp(status, "optimal") == 0 ? walker::QpStatus::Optimal : walker::QpStatus::Infeasible;
  r.x.resize(n);
  if (!word(f, "x") || !readVec(f, r.x) || !word(f, "active")) return false;
  r.active.clear();
  for (;;) {
    if (std::fscanf(f, "%255s", buf) != 1) return false;
    if (std::strcmp(buf, "end") == 0) break;
    r.active.push_back(std::atoi(buf));
  }
  return true;
}

}  // namespace telemetry
