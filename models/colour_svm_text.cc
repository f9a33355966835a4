// ColourSvm's model text: ModelText writes libsvm's model format at full
// precision and FromModelText reads it back with line-numbered errors,
// checked against what the manifest says.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "models/colour_svm.h"
#include "models/colour_svm_impl.h"

namespace actsee::models {
namespace {

using internal::IsRbf;

// Splits a line on blanks.
std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

bool ParseDouble(std::string_view s, double* out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(*out);
}

bool ParseInt(std::string_view s, int* out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Why the model text is written and read here rather than by libsvm's
// svm_save_model / svm_load_model: svm_save_model prints the
// coefficients with %.16g and the support vectors' values with %.8g, so a
// reloaded model would not predict exactly what the trained one did; and
// svm_load_model returns null on a fault without saying which line or field,
// and cannot check the model against the manifest (kernel, gamma, types,
// input width). Tested in tests/models/colour_svm_test.cc:
// SaveThenLoadPredictsIdenticallyOnAThousandInputs,
// MalformedModelTextIsRejectedWithTheLine, and LibsvmItselfReadsTheModelFile
// (the format stays libsvm's).

// The parts of a libsvm model, as read from its text.
struct ParsedModel {
  int nr_class = 0;
  int total_sv = 0;
  std::vector<double> rho, prob_a, prob_b, sv_coef;  // sv_coef [nr_class - 1][total_sv]
  std::vector<int> label, n_sv;
  std::vector<svm_node> sv_nodes;
  std::vector<std::size_t> sv_offsets;
};

void CheckModelInputs(const std::string& file, int width, int num_types,
                      const ColourSvmOptions& options, const FeatureScaling& scaling) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(file + ": " + why);
  if (width <= 0 || num_types < 2) {
    throw InputError(
        fmt::format("{}: input_width {} / types {}: expected > 0 / >= 2", file, width, num_types));
  }
  if (static_cast<int>(scaling.min.size()) != width ||
      static_cast<int>(scaling.max.size()) != width) {
    throw InputError(fmt::format("{}: scaling: expected {} min and max values, got {} and {}", file,
                                 width, scaling.min.size(), scaling.max.size()));
  }
  for (int c = 0; c < width; ++c) {
    if (!std::isfinite(scaling.min[c]) || !std::isfinite(scaling.max[c]) ||
        scaling.max[c] < scaling.min[c]) {
      throw InputError(fmt::format("{}: scaling[{}]: expected finite min <= max, got {} and {}",
                                   file, c, scaling.min[c], scaling.max[c]));
    }
  }
}

std::vector<std::string_view> SplitLines(std::string_view all) {
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < all.size();) {
    std::size_t end = all.find('\n', start);
    if (end == std::string_view::npos) end = all.size();
    lines.push_back(all.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// One header line's tokens, with the checks every field shares.
struct HeaderLine {
  const std::string& file;
  std::size_t n;  // 0-based line
  std::vector<std::string_view> tok;
  std::string key;

  InputError Bad(const std::string& what) const {
    return InputError(fmt::format("{}: line {}: {}", file, n + 1, what));
  }
  void Count(std::size_t expected) const {
    if (tok.size() != expected + 1)
      throw Bad(fmt::format("{}: expected {} values, got {}", key, expected, tok.size() - 1));
  }
  void Ints(std::size_t expected, std::vector<int>* out) const {
    Count(expected);
    out->clear();
    for (std::size_t i = 1; i < tok.size(); ++i) {
      int v = 0;
      if (!ParseInt(tok[i], &v)) throw Bad(fmt::format("{}: not an integer: '{}'", key, tok[i]));
      out->push_back(v);
    }
  }
  void Doubles(std::size_t expected, std::vector<double>* out) const {
    Count(expected);
    out->clear();
    for (std::size_t i = 1; i < tok.size(); ++i) {
      double v = 0;
      if (!ParseDouble(tok[i], &v))
        throw Bad(fmt::format("{}: not a finite number: '{}'", key, tok[i]));
      out->push_back(v);
    }
  }
};

// The model text of one file, read against what the manifest says.
struct ModelTextReader {
  const std::string& file;
  std::vector<std::string_view> lines;
  int num_types;
  const ColourSvmOptions& options;

  InputError Bad(std::size_t line, const std::string& what) const {
    return InputError(fmt::format("{}: line {}: {}", file, line + 1, what));
  }

  // Reads the header into m; returns the line of "SV".
  std::size_t Header(ParsedModel* m) const {
    std::set<std::string> seen;
    std::size_t n = 0;
    for (; n < lines.size(); ++n) {
      HeaderLine h{file, n, Tokens(lines[n]), ""};
      if (h.tok.empty()) throw h.Bad("empty line in the header");
      h.key = std::string(h.tok[0]);
      if (h.key == "SV") break;
      if (!seen.insert(h.key).second) throw h.Bad(h.key + ": given twice");
      Field(h, m);
    }
    if (n == lines.size())
      throw InputError(file + ": no 'SV' line: the file is truncated or not a libsvm model");
    for (const char* key :
         {"svm_type", "kernel_type", "nr_class", "total_sv", "rho", "label", "nr_sv"}) {
      if (seen.count(key) == 0)
        throw InputError(fmt::format("{}: header field '{}' is missing", file, key));
    }
    if (IsRbf(options.kernel) && seen.count("gamma") == 0)
      throw InputError(file + ": header field 'gamma' is missing");
    if (seen.count("probA") != seen.count("probB"))
      throw InputError(file + ": probA and probB must come together");
    long sum = 0;
    for (int v : m->n_sv) sum += v;
    if (sum != m->total_sv) {
      throw InputError(
          fmt::format("{}: nr_sv: the counts sum to {}, total_sv says {}", file, sum, m->total_sv));
    }
    return n;
  }

  void Field(const HeaderLine& h, ParsedModel* m) const {
    const std::string& key = h.key;
    if (key == "svm_type") {
      h.Count(1);
      if (h.tok[1] != "c_svc")
        throw h.Bad(fmt::format("svm_type: expected c_svc, got '{}'", h.tok[1]));
    } else if (key == "kernel_type") {
      h.Count(1);
      const char* expected = IsRbf(options.kernel) ? "rbf" : "linear";
      if (h.tok[1] != expected) {
        throw h.Bad(fmt::format("kernel_type: the manifest's kernel {} needs {}, got '{}'",
                                SvmKernelName(options.kernel), expected, h.tok[1]));
      }
    } else if (key == "gamma") {
      h.Count(1);
      double g = 0;
      if (!ParseDouble(h.tok[1], &g) || g <= 0)
        throw h.Bad(fmt::format("gamma: expected a number > 0, got '{}'", h.tok[1]));
      if (IsRbf(options.kernel) && g != std::exp2(options.log2_gamma)) {
        throw h.Bad(fmt::format("gamma: {} differs from the manifest's 2^log2_gamma = {}", g,
                                std::exp2(options.log2_gamma)));
      }
    } else if (key == "nr_class") {
      h.Count(1);
      if (!ParseInt(h.tok[1], &m->nr_class) || m->nr_class < 2 || m->nr_class > num_types) {
        throw h.Bad(
            fmt::format("nr_class: expected an integer in [2, {}], got '{}'", num_types, h.tok[1]));
      }
    } else if (key == "total_sv") {
      h.Count(1);
      if (!ParseInt(h.tok[1], &m->total_sv) || m->total_sv < 1 || m->total_sv > 100000000) {
        throw h.Bad(fmt::format("total_sv: expected a positive integer, got '{}'", h.tok[1]));
      }
    } else if (key == "rho" || key == "probA" || key == "probB" || key == "label" ||
               key == "nr_sv") {
      PerClassField(h, m);
    } else {
      throw h.Bad(fmt::format("unknown header field '{}'", key));
    }
  }

  // rho, probA, probB (one value per pair of classes), label, nr_sv (one per class).
  void PerClassField(const HeaderLine& h, ParsedModel* m) const {
    if (m->nr_class == 0) throw h.Bad(h.key + ": given before nr_class");
    const std::size_t pairs = static_cast<std::size_t>(m->nr_class * (m->nr_class - 1) / 2);
    const std::size_t classes = static_cast<std::size_t>(m->nr_class);
    if (h.key == "rho") {
      h.Doubles(pairs, &m->rho);
    } else if (h.key == "probA") {
      h.Doubles(pairs, &m->prob_a);
    } else if (h.key == "probB") {
      h.Doubles(pairs, &m->prob_b);
    } else if (h.key == "label") {
      h.Ints(classes, &m->label);
      std::set<int> distinct;
      for (int v : m->label) {
        if (v < 0 || v >= num_types || !distinct.insert(v).second) {
          throw h.Bad(
              fmt::format("label: expected distinct type ids in [0, {}), got {}", num_types, v));
        }
      }
    } else {
      h.Ints(classes, &m->n_sv);
      for (int v : m->n_sv) {
        if (v < 0) throw h.Bad(fmt::format("nr_sv: expected counts >= 0, got {}", v));
      }
    }
  }

  // The total_sv lines from `line` on: nr_class - 1 coefficients, then
  // index:value pairs with increasing indices in [1, kept]; nothing after.
  void SupportVectors(std::size_t line, int kept, ParsedModel* m) const {
    m->sv_coef.assign(static_cast<std::size_t>(m->nr_class - 1) * m->total_sv, 0.0);
    for (int i = 0; i < m->total_sv; ++i, ++line) {
      if (line >= lines.size() || Tokens(lines[line]).empty()) {
        throw InputError(
            fmt::format("{}: support vector {} of {} is missing: the file is truncated", file,
                        i + 1, m->total_sv));
      }
      SupportVector(line, i, kept, m);
    }
    for (; line < lines.size(); ++line) {
      if (!Tokens(lines[line]).empty()) throw Bad(line, "text after the last support vector");
    }
  }

  void SupportVector(std::size_t line, int i, int kept, ParsedModel* m) const {
    const auto tok = Tokens(lines[line]);
    if (static_cast<int>(tok.size()) < m->nr_class - 1) {
      throw Bad(line, fmt::format("expected {} coefficients", m->nr_class - 1));
    }
    for (int j = 0; j + 1 < m->nr_class; ++j) {
      double v = 0;
      if (!ParseDouble(tok[j], &v))
        throw Bad(line, fmt::format("coefficient {}: not a finite number: '{}'", j + 1, tok[j]));
      m->sv_coef[static_cast<std::size_t>(j) * m->total_sv + i] = v;
    }
    m->sv_offsets.push_back(m->sv_nodes.size());
    int last = 0;
    for (std::size_t t = m->nr_class - 1; t < tok.size(); ++t) {
      const std::size_t colon = tok[t].find(':');
      int index = 0;
      double value = 0;
      if (colon == std::string_view::npos || !ParseInt(tok[t].substr(0, colon), &index) ||
          !ParseDouble(tok[t].substr(colon + 1), &value)) {
        throw Bad(line, fmt::format("expected index:value, got '{}'", tok[t]));
      }
      if (index <= last || index > kept) {
        throw Bad(line, fmt::format("feature index {}: expected increasing indices in [1, {}]",
                                    index, kept));
      }
      last = index;
      m->sv_nodes.push_back(svm_node{index, value});
    }
    m->sv_nodes.push_back(svm_node{-1, 0.0});
  }
};

}  // namespace

std::string ColourSvm::ModelText() const {
  ACTSEE_DEMAND(impl_ != nullptr, "ColourSvm is not trained");
  const Impl& m = *impl_;
  std::string s = "svm_type c_svc\n";
  s += fmt::format("kernel_type {}\n", IsRbf(m.options.kernel) ? "rbf" : "linear");
  if (IsRbf(m.options.kernel)) s += fmt::format("gamma {:.17g}\n", m.model.param.gamma);
  s += fmt::format("nr_class {}\ntotal_sv {}\nrho", m.nr_class, m.total_sv);
  for (double v : m.rho) s += fmt::format(" {:.17g}", v);
  s += "\nlabel";
  for (int v : m.label) s += fmt::format(" {}", v);
  if (!m.prob_a.empty()) {
    s += "\nprobA";
    for (double v : m.prob_a) s += fmt::format(" {:.17g}", v);
    s += "\nprobB";
    for (double v : m.prob_b) s += fmt::format(" {:.17g}", v);
  }
  s += "\nnr_sv";
  for (int v : m.n_sv) s += fmt::format(" {}", v);
  s += "\nSV\n";
  for (int i = 0; i < m.total_sv; ++i) {
    for (int j = 0; j + 1 < m.nr_class; ++j)
      s += fmt::format("{:.17g} ", m.sv_coef[static_cast<std::size_t>(j) * m.total_sv + i]);
    for (const svm_node* p = m.sv_ptrs[i]; p->index != -1; ++p)
      s += fmt::format("{}:{:.17g} ", p->index, p->value);
    s += "\n";
  }
  return s;
}

ColourSvm ColourSvm::FromModelText(const std::string& text, const std::string& file, int width,
                                   int num_types, const ColourSvmOptions& options,
                                   const FeatureScaling& scaling) {
  CheckModelInputs(file, width, num_types, options, scaling);
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->scaling = scaling;
  impl->width = width;
  impl->num_types = num_types;
  impl->KeepColumns();
  const ModelTextReader reader{file, SplitLines(text), num_types, options};
  ParsedModel m;
  const std::size_t sv_line = reader.Header(&m);
  reader.SupportVectors(sv_line + 1, static_cast<int>(impl->kept_columns.size()), &m);
  impl->nr_class = m.nr_class;
  impl->total_sv = m.total_sv;
  impl->rho = std::move(m.rho);
  impl->prob_a = std::move(m.prob_a);
  impl->prob_b = std::move(m.prob_b);
  impl->label = std::move(m.label);
  impl->n_sv = std::move(m.n_sv);
  impl->sv_coef = std::move(m.sv_coef);
  impl->sv_nodes = std::move(m.sv_nodes);
  impl->sv_offsets = std::move(m.sv_offsets);
  impl->Bind();
  internal::SilenceLibsvm();
  ColourSvm svm;
  svm.impl_ = std::move(impl);
  return svm;
}

}  // namespace actsee::models
