#include "core/analysis/candidates.h"

#include <string>

namespace ks {

void CandidateTable::reserve(size_t rows) {
  for_each_column(*this, [rows](auto& column) { column.reserve(rows); });
}

void CandidateTable::clear() {
  for_each_column(*this, [](auto& column) { column.clear(); });
}

void CandidateTable::push_back(const Candidate& c) {
  src_clip.push_back(c.src_clip);
  src_frame.push_back(c.src_frame);
  dst_clip.push_back(c.dst_clip);
  dst_frame.push_back(c.dst_frame);
  distance.push_back(c.distance);
  theta.push_back(c.theta);
  x0.push_back(c.x0);
  z0.push_back(c.z0);
  posture.push_back(c.posture);
  s_body.push_back(c.s_body);
  s_effort.push_back(c.s_effort);
  s_shape.push_back(c.s_shape);
  s_space.push_back(c.s_space);
}

Candidate CandidateTable::row(size_t k) const {
  return Candidate{src_clip[k], src_frame[k], dst_clip[k], dst_frame[k], distance[k],
                   theta[k],    x0[k],        z0[k],       posture[k],   s_body[k],
                   s_effort[k], s_shape[k],   s_space[k]};
}

Status validate_candidate_table(const CandidateTable& table) {
  const size_t n = table.size();
  bool same = true;
  for_each_column(table, [&](const auto& column) { same = same && column.size() == n; });
  if (!same) {
    return Error{"candidate table: columns of different lengths (" + std::to_string(n) +
                 " source clips)"};
  }
  return Ok{};
}

}  // namespace ks
