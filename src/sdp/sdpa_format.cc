// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sdp/sdpa_format.h"

#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "aerolpv/io/atomic_file.h"

namespace aerolpv::sdp {

namespace {
void write_entries(std::ostream& out, int matrix, int block, const Eigen::MatrixXd& m, double scale) {
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = i; j < m.cols(); ++j) {
      const double v = scale * m(i, j);
      if (v != 0.0) out << fmt::format("{} {} {} {} {:.17g}\n", matrix, block, i + 1, j + 1, v);
    }
  }
}
}  // namespace

void write_sdpa(const LmiProblem& problem, std::ostream& out) {
  out << "\"aerolpv LMI problem: min c'x s.t. sum_i x_i G_i - G_0 >= 0\n";
  for (size_t b = 0; b < problem.lmis().size(); ++b) {
    out << fmt::format("\"block {}: {}\n", b + 1, problem.lmis()[b].name);
  }
  out << problem.num_variables() << "\n" << problem.lmis().size() << "\n";
  for (size_t b = 0; b < problem.lmis().size(); ++b) {
    out << (b ? " " : "") << problem.lmis()[b].F.rows();
  }
  out << "\n";
  const Eigen::VectorXd c = problem.objective();
  for (int i = 0; i < c.size(); ++i) out << (i ? " " : "") << fmt::format("{:.17g}", c(i));
  out << "\n";
  for (size_t b = 0; b < problem.lmis().size(); ++b) {
    const Lmi& lmi = problem.lmis()[b];
    Eigen::MatrixXd G0 = lmi.F.constant();
    G0.diagonal().array() += lmi.margin;
    write_entries(out, 0, static_cast<int>(b) + 1, G0, 1.0);
    for (const auto& [var, coeff] : lmi.F.terms()) {
      write_entries(out, var + 1, static_cast<int>(b) + 1, coeff, -1.0);
    }
  }
}

void write_sdpa(const LmiProblem& problem, const std::filesystem::path& path) {
  std::ostringstream out;
  write_sdpa(problem, out);
  write_file_atomically(path, out.str());
}

}  // namespace aerolpv::sdp
