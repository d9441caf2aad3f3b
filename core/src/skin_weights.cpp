#include "zoo/skin_weights.h"

#include "text_file_util.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/util.h"

namespace zoo {

namespace {

void check_influences(int k, const std::string& what) {
  if (k < 1 || k > kMaxInfluences)
    throw InvalidInput(what + ": influences per vertex must be 1.." + std::to_string(kMaxInfluences) + ", got " +
                       std::to_string(k));
}

// Keeps the K largest (value, bone) pairs of one row, descending (ties: lower bone first).
struct TopK {
  int k = 0, n = 0;
  std::array<double, kMaxInfluences> w{};
  std::array<int, kMaxInfluences> b{};
  explicit TopK(int k_) : k(k_) {}
  void offer(double value, int bone) {
    int pos;
    if (n < k) {
      pos = n++;
    } else {
      if (k < 1 || !(value > w[static_cast<size_t>(k - 1)])) return;
      pos = k - 1;
    }
    while (pos > 0 && w[pos - 1] < value) {
      w[pos] = w[pos - 1];
      b[pos] = b[pos - 1];
      --pos;
    }
    w[pos] = value;
    b[pos] = bone;
  }
};

std::string vertex_bone(Eigen::Index i, Eigen::Index b) {
  return "vertex " + std::to_string(i) + ", bone " + std::to_string(b);
}

// Fills row i of `out` from the kept pairs of `top`, renormalised.
void store_row(const TopK& top, SkinWeights& out, Eigen::Index i) {
  double sum = 0;
  for (int s = 0; s < top.n; ++s) sum += top.w[s];
  for (int s = 0; s < out.influences; ++s) {
    if (s < top.n) {
      out.bone(i, s) = top.b[s];
      out.weight(i, s) = top.w[s] / sum;
    } else {
      out.bone(i, s) = 0;
      out.weight(i, s) = 0.0;
    }
  }
}

void append_double(std::string& s, double v) {
  if (v == 0.0) {
    s += '0';
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  s.append(buf, r.ptr);
}

}  // namespace

SkinWeights skin_weights_from_dense(const Eigen::MatrixXd& W, int influences, double min_weight) {
  check_influences(influences, "skin weights");
  if (!(min_weight >= 0) || !std::isfinite(min_weight))
    throw InvalidInput("skin weights: min_weight must be finite and >= 0");
  SkinWeights out;
  out.influences = influences;
  out.bone.resize(W.rows(), influences);
  out.weight.resize(W.rows(), influences);
  for (Eigen::Index i = 0; i < W.rows(); ++i) {
    TopK top(influences);
    double best = 0;
    Eigen::Index best_bone = -1;
    for (Eigen::Index b = 0; b < W.cols(); ++b) {
      const double w = W(i, b);
      if (!std::isfinite(w)) throw InvalidInput("skin weights: " + vertex_bone(i, b) + ": weight is not finite");
      if (w < 0) throw InvalidInput("skin weights: " + vertex_bone(i, b) + ": weight is negative");
      if (w > best) best = w, best_bone = b;
      if (w > 0 && w >= min_weight) top.offer(w, static_cast<int>(b));
    }
    if (best_bone < 0) throw InvalidInput("skin weights: vertex " + std::to_string(i) + " has no positive weight");
    if (top.n == 0) top.offer(best, static_cast<int>(best_bone));
    store_row(top, out, i);
  }
  return out;
}

Eigen::MatrixXd skin_weights_to_dense(const SkinWeights& weights, int bone_count) {
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(weights.weight.rows(), std::max(bone_count, 0));
  for (Eigen::Index i = 0; i < weights.weight.rows(); ++i)
    for (Eigen::Index s = 0; s < weights.weight.cols(); ++s) {
      const double w = weights.weight(i, s);
      if (w == 0) continue;
      const int b = weights.bone(i, s);
      if (b < 0 || b >= bone_count)
        throw InvalidInput("skin weights: vertex " + std::to_string(i) + " uses bone " + std::to_string(b) +
                           ", but there are only " + std::to_string(bone_count) + " bones");
      W(i, b) += w;
    }
  return W;
}

void validate_skin_weights(const SkinWeights& weights, int vertex_count, int bone_count, const std::string& what) {
  check_influences(weights.influences, what);
  const Eigen::Index K = weights.influences;
  if (weights.weight.rows() != vertex_count || weights.bone.rows() != vertex_count)
    throw InvalidInput(what + ": has " + std::to_string(weights.weight.rows()) + " rows for a mesh of " +
                       std::to_string(vertex_count) + " vertices");
  if (weights.weight.cols() != K || weights.bone.cols() != K)
    throw InvalidInput(what + ": matrices have " + std::to_string(weights.weight.cols()) + " columns, expected " +
                       std::to_string(K) + " (influences)");
  for (Eigen::Index i = 0; i < vertex_count; ++i) {
    const std::string v = what + ": vertex " + std::to_string(i);
    double sum = 0;
    for (Eigen::Index s = 0; s < K; ++s) {
      const double w = weights.weight(i, s);
      const int b = weights.bone(i, s);
      if (!std::isfinite(w)) throw InvalidInput(v + ": weight " + std::to_string(s) + " is not finite");
      if (w < 0 || w > 1 + 1e-12) throw InvalidInput(v + ": weight " + std::to_string(w) + " is outside [0, 1]");
      if (s > 0 && w > weights.weight(i, s - 1)) throw InvalidInput(v + ": weights are not sorted descending");
      if (b < 0 || b >= bone_count)
        throw InvalidInput(v + ": bone index " + std::to_string(b) + " is outside [0, " + std::to_string(bone_count) +
                           ")");
      if (w == 0 && b != 0)
        throw InvalidInput(v + ": padding slot " + std::to_string(s) + " has bone " + std::to_string(b) +
                           " (expected 0)");
      if (w > 0)
        for (Eigen::Index t = 0; t < s; ++t)
          if (weights.bone(i, t) == b) throw InvalidInput(v + ": bone " + std::to_string(b) + " is used twice");
      sum += w;
    }
    if (std::abs(sum - 1.0) > 1e-6) throw InvalidInput(v + ": weights sum to " + std::to_string(sum) + ", expected 1");
  }
}

SkinWeights read_attachment(const std::string& path, int vertex_count, int bone_count, int influences,
                            double min_weight) {
  check_influences(influences, path);
  if (vertex_count < 0) throw InvalidInput(path + ": negative vertex count");
  const std::string text = detail::read_text_file(path, "weights file");

  SkinWeights out;
  out.influences = influences;
  out.bone.resize(vertex_count, influences);
  out.weight.resize(vertex_count, influences);

  const char* p = text.data();
  const char* const end = p + text.size();
  int line = 0;         // physical line number (1-based) of the line being parsed
  int rows = 0;         // data lines read
  int blank_since = 0;  // first line of a run of blank lines after the last data line (0: none)
  while (p < end) {
    ++line;
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    if (!eol) eol = end;
    // Tokenise [p, eol).
    TopK top(influences);
    int cols = 0;
    double best = 0;
    int best_bone = -1;
    const char* q = p;
    while (true) {
      while (q < eol && (*q == ' ' || *q == '\t' || *q == '\r' || *q == '\v' || *q == '\f')) ++q;
      if (q >= eol) break;
      const char* tok = q;
      while (q < eol && !(*q == ' ' || *q == '\t' || *q == '\r' || *q == '\v' || *q == '\f')) ++q;
      const char* num = (*tok == '+') ? tok + 1 : tok;
      double w = 0;
      const auto r = std::from_chars(num, q, w);
      const std::string token = detail::shown(std::string_view(tok, static_cast<size_t>(q - tok)));
      if (r.ec == std::errc::result_out_of_range)
        throw ParseError(path, line, "weight " + std::to_string(cols + 1) + " ('" + token + "') is out of range");
      if (r.ec != std::errc() || r.ptr != q)
        throw ParseError(path, line, "weight " + std::to_string(cols + 1) + " ('" + token + "') is not a number");
      if (!std::isfinite(w))
        throw ParseError(path, line, "weight " + std::to_string(cols + 1) + " ('" + token + "') is not finite");
      if (w < 0) throw ParseError(path, line, "weight " + std::to_string(cols + 1) + " (" + token + ") is negative");
      if (bone_count > 0 && cols >= bone_count) {
        // Count the rest for the message.
        int total = cols + 1;
        while (true) {
          while (q < eol && std::isspace(static_cast<unsigned char>(*q))) ++q;
          if (q >= eol) break;
          while (q < eol && !std::isspace(static_cast<unsigned char>(*q))) ++q;
          ++total;
        }
        throw ParseError(
            path, line,
            "has " + std::to_string(total) + " weights, expected " + std::to_string(bone_count) + " (one per bone)");
      }
      if (w > best) best = w, best_bone = cols;
      if (w > 0 && w >= min_weight) top.offer(w, cols);
      ++cols;
    }
    p = (eol < end) ? eol + 1 : end;
    if (cols == 0) {
      if (!blank_since) blank_since = line;
      continue;
    }
    if (blank_since) throw ParseError(path, blank_since, "empty line (expected one line of weights per vertex)");
    if (rows >= vertex_count)
      throw ParseError(path, line, "more lines than the mesh has vertices (" + std::to_string(vertex_count) + ")");
    if (bone_count <= 0) bone_count = cols;
    if (cols != bone_count)
      throw ParseError(
          path, line,
          "has " + std::to_string(cols) + " weights, expected " + std::to_string(bone_count) + " (one per bone)");
    if (best_bone < 0) throw ParseError(path, line, "all weights are 0 (vertex " + std::to_string(rows) + ")");
    if (top.n == 0) top.offer(best, best_bone);
    store_row(top, out, rows);
    ++rows;
  }
  if (rows != vertex_count)
    throw ParseError(path, line,
                     "file ends after " + std::to_string(rows) + " lines of weights, expected " +
                         std::to_string(vertex_count) + " (one per vertex)");
  return out;
}

void write_attachment(const std::string& path, const SkinWeights& weights, int bone_count) {
  validate_skin_weights(weights, weights.vertex_count(), bone_count, path);
  std::string text;
  text.reserve(static_cast<size_t>(weights.vertex_count()) * static_cast<size_t>(bone_count) * 3);
  std::vector<double> row(static_cast<size_t>(bone_count));
  for (Eigen::Index i = 0; i < weights.weight.rows(); ++i) {
    std::fill(row.begin(), row.end(), 0.0);
    for (Eigen::Index s = 0; s < weights.weight.cols(); ++s) row[weights.bone(i, s)] += weights.weight(i, s);
    for (int b = 0; b < bone_count; ++b) {
      if (b) text += ' ';
      append_double(text, row[b]);
    }
    text += '\n';
  }
  write_file_atomically(path, text);
}

}  // namespace zoo
