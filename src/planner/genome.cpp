#include "evoprog/planner/genome.hpp"

#include <fmt/format.h>

#include "evoprog/core/error.hpp"

namespace evoprog {

const std::vector<GenomeField>& genome_fields() {
  static const std::vector<GenomeField> f = {
      {"#CP", 0, 2, "number of control points"},
      {"#P", 2, 2, "number of populations"},
      {"#I", 4, 3, "individuals per population"},
      {"Di", 7, 2, "division of populations"},
      {"Cv", 9, 2, "smoothing curve"},
      {"So", 11, 2, "constraint-handling sort"},
      {"So_param", 13, 3, "the sort's parameter"},
      {"Elitism", 16, 2, "share kept unchanged"},
      {"Rank", 18, 2, "rank score"},
      {"Se", 20, 2, "selection"},
      {"Se_param", 22, 2, "selection parameter"},
      {"Exploit", 24, 3, "exploitation operator"},
      {"Exploit_param", 27, 2, "exploitation parameter"},
      {"Twins", 29, 1, "keep both children"},
      {"Explore", 30, 3, "exploration operator"},
      {"Explore_param", 33, 2, "exploration parameter"},
      {"Infer", 35, 1, "keep a worse explored child"},
      {"End", 36, 1, "ending criterion"},
      {"End_param", 37, 3, "its bound"},
      {"Case1", 40, 2, "prematurity test"},
      {"Case1_param", 42, 2, "its parameter"},
      {"Case2", 44, 2, "action on a population similar to a solved one"},
      {"Case2_param", 46, 2, "similarity threshold"},
      {"Case3", 48, 1, "restart a population that stopped early"},
      {"Cell", 49, 1, "cellular mating"},
      {"Injc", 50, 2, "injection share"},
      {"Rpar", 52, 2, "repair"},
      {"Mgrt", 54, 2, "migration rate"},
      {"Anti", 56, 2, "antibody pressure"},
      {"Fbcl", 58, 1, "forbid clones"},
      {"Decy", 59, 2, "decay factor"},
      {"PFIH", 61, 3, "push-forward insertion heuristic"},
  };
  return f;
}

unsigned field_value(std::uint64_t g, const GenomeField& f) {
  return static_cast<unsigned>((g >> (64 - f.first_bit - f.bits)) & ((1u << f.bits) - 1u));
}

namespace {

std::uint64_t put(std::uint64_t g, int first, int bits, unsigned v) {
  const int shift = 64 - first - bits;
  const std::uint64_t mask = ((std::uint64_t{1} << bits) - 1) << shift;
  return (g & ~mask) | ((static_cast<std::uint64_t>(v) << shift) & mask);
}

unsigned get(std::uint64_t g, int first, int bits) {
  return static_cast<unsigned>((g >> (64 - first - bits)) & ((std::uint64_t{1} << bits) - 1));
}

template <class E>
E as(unsigned v) {
  return static_cast<E>(v);
}

}  // namespace

PlannerSpec decode(std::uint64_t g) {
  PlannerSpec s;
  s.control_points = as<ControlPointRule>(get(g, 0, 2));
  s.populations = static_cast<std::uint8_t>(get(g, 2, 2));
  s.individuals = static_cast<std::uint8_t>(get(g, 4, 3));
  s.division = as<Division>(get(g, 7, 2));
  s.smoother = as<SmootherKind>(get(g, 9, 2));
  s.sort = as<SortKind>(get(g, 11, 2));
  s.sort_param = static_cast<std::uint8_t>(get(g, 13, 3));
  s.elitism = static_cast<std::uint8_t>(get(g, 16, 2));
  s.rank = as<RankKind>(get(g, 18, 2));
  s.selection = as<SelectionKind>(get(g, 20, 2));
  s.selection_param = static_cast<std::uint8_t>(get(g, 22, 2));
  s.exploit = as<ExploitKind>(get(g, 24, 3));
  s.exploit_param = static_cast<std::uint8_t>(get(g, 27, 2));
  s.twins = get(g, 29, 1) != 0;
  s.explore = as<ExploreKind>(get(g, 30, 3));
  s.explore_param = static_cast<std::uint8_t>(get(g, 33, 2));
  s.infer = get(g, 35, 1) != 0;
  s.end = as<EndKind>(get(g, 36, 1));
  s.end_param = static_cast<std::uint8_t>(get(g, 37, 3));
  s.premature = as<PrematureKind>(get(g, 40, 2));
  s.premature_param = static_cast<std::uint8_t>(get(g, 42, 2));
  s.similar = as<SimilarAction>(get(g, 44, 2));
  s.similar_param = static_cast<std::uint8_t>(get(g, 46, 2));
  s.restart = get(g, 48, 1) != 0;
  s.cellular = get(g, 49, 1) != 0;
  s.injection = static_cast<std::uint8_t>(get(g, 50, 2));
  s.repair = as<RepairKind>(get(g, 52, 2));
  s.migration = static_cast<std::uint8_t>(get(g, 54, 2));
  s.antibody = static_cast<std::uint8_t>(get(g, 56, 2));
  s.forbid_clones = get(g, 58, 1) != 0;
  s.decay = static_cast<std::uint8_t>(get(g, 59, 2));
  s.pfih = static_cast<std::uint8_t>(get(g, 61, 3));
  return s;
}

bool encodable(const PlannerSpec& s) {
  auto fits = [](unsigned v, int bits) { return v < (1u << bits); };
  return fits(static_cast<unsigned>(s.control_points), 2) && fits(s.populations, 2) && fits(s.individuals, 3) &&
         fits(static_cast<unsigned>(s.division), 2) && fits(static_cast<unsigned>(s.smoother), 2) &&
         fits(static_cast<unsigned>(s.sort), 2) && fits(s.sort_param, 3) && fits(s.elitism, 2) &&
         fits(static_cast<unsigned>(s.rank), 2) && fits(static_cast<unsigned>(s.selection), 2) &&
         fits(s.selection_param, 2) && fits(static_cast<unsigned>(s.exploit), 3) && fits(s.exploit_param, 2) &&
         fits(static_cast<unsigned>(s.explore), 3) && fits(s.explore_param, 2) &&
         fits(static_cast<unsigned>(s.end), 1) && fits(s.end_param, 3) && fits(static_cast<unsigned>(s.premature), 2) &&
         fits(s.premature_param, 2) && fits(static_cast<unsigned>(s.similar), 2) && fits(s.similar_param, 2) &&
         fits(s.injection, 2) && fits(static_cast<unsigned>(s.repair), 2) && fits(s.migration, 2) &&
         fits(s.antibody, 2) && fits(s.decay, 2) && fits(s.pfih, 3);
}

std::uint64_t encode(const PlannerSpec& s) {
  if (!encodable(s))
    throw ConfigError("this planner uses a library operator outside the 64-bit genome; it has no genome string");
  std::uint64_t g = 0;
  g = put(g, 0, 2, static_cast<unsigned>(s.control_points));
  g = put(g, 2, 2, s.populations);
  g = put(g, 4, 3, s.individuals);
  g = put(g, 7, 2, static_cast<unsigned>(s.division));
  g = put(g, 9, 2, static_cast<unsigned>(s.smoother));
  g = put(g, 11, 2, static_cast<unsigned>(s.sort));
  g = put(g, 13, 3, s.sort_param);
  g = put(g, 16, 2, s.elitism);
  g = put(g, 18, 2, static_cast<unsigned>(s.rank));
  g = put(g, 20, 2, static_cast<unsigned>(s.selection));
  g = put(g, 22, 2, s.selection_param);
  g = put(g, 24, 3, static_cast<unsigned>(s.exploit));
  g = put(g, 27, 2, s.exploit_param);
  g = put(g, 29, 1, s.twins ? 1u : 0u);
  g = put(g, 30, 3, static_cast<unsigned>(s.explore));
  g = put(g, 33, 2, s.explore_param);
  g = put(g, 35, 1, s.infer ? 1u : 0u);
  g = put(g, 36, 1, static_cast<unsigned>(s.end));
  g = put(g, 37, 3, s.end_param);
  g = put(g, 40, 2, static_cast<unsigned>(s.premature));
  g = put(g, 42, 2, s.premature_param);
  g = put(g, 44, 2, static_cast<unsigned>(s.similar));
  g = put(g, 46, 2, s.similar_param);
  g = put(g, 48, 1, s.restart ? 1u : 0u);
  g = put(g, 49, 1, s.cellular ? 1u : 0u);
  g = put(g, 50, 2, s.injection);
  g = put(g, 52, 2, static_cast<unsigned>(s.repair));
  g = put(g, 54, 2, s.migration);
  g = put(g, 56, 2, s.antibody);
  g = put(g, 58, 1, s.forbid_clones ? 1u : 0u);
  g = put(g, 59, 2, s.decay);
  g = put(g, 61, 3, s.pfih);
  return g;
}

std::string genome_to_string(std::uint64_t g) {
  std::string s(64, '0');
  for (int i = 0; i < 64; ++i) s[i] = ((g >> (63 - i)) & 1) ? '1' : '0';
  return s;
}

std::string genome_to_hex(std::uint64_t g) { return fmt::format("0x{:016x}", g); }

bool looks_like_genome(const std::string& text) {
  return text.rfind("0x", 0) == 0 || (text.size() == 64 && text.find_first_not_of("01") == std::string::npos);
}

std::uint64_t parse_genome(const std::string& text) {
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    const std::string h = text.substr(2);
    if (h.size() > 16)
      throw ConfigError(fmt::format("genome '{}': {} hex digits, at most 16 fit in 64 bits", text, h.size()));
    std::uint64_t g = 0;
    for (char c : h) {
      int d;
      if (c >= '0' && c <= '9')
        d = c - '0';
      else if (c >= 'a' && c <= 'f')
        d = c - 'a' + 10;
      else if (c >= 'A' && c <= 'F')
        d = c - 'A' + 10;
      else
        throw ConfigError(fmt::format("genome '{}': '{}' is not a hex digit", text, c));
      g = (g << 4) | static_cast<std::uint64_t>(d);
    }
    return g;
  }
  if (text.size() != 64)
    throw ConfigError(
        fmt::format("genome '{}': expected 64 characters of 0/1 or 0x followed by hex digits, got {} characters",
                    text.size() > 70 ? text.substr(0, 67) + "..." : text, text.size()));
  std::uint64_t g = 0;
  for (std::size_t i = 0; i < 64; ++i) {
    if (text[i] != '0' && text[i] != '1')
      throw ConfigError(fmt::format("genome: character {} is '{}', not 0 or 1", i, text[i]));
    g = (g << 1) | static_cast<std::uint64_t>(text[i] == '1');
  }
  return g;
}

}  // namespace evoprog

namespace evoprog {

const std::vector<std::string>& genome_value_names(std::size_t field) {
  // One entry per value of each field of genome_fields(), in code order. The
  // operators' pages in docs/ give the formulas; this table is the reference
  // that `evoprog genome reference` prints into docs/genome.md.
  static const std::vector<std::vector<std::string>> names = {
      {"per 10 map units: floor(d/10)+2", "per 5: floor(d/5)+2", "per 2: floor(d/2)+2", "per 1: floor(d/1)+2"},
      {"1", "2", "5", "10"},
      {"5", "10", "20", "40", "100", "200", "400", "600"},
      {"default (independent, migration only)", "island model (ring migration every 5 generations)",
       "MAPS (populations specialise by schedule)", "CEGDA (worst population re-seeded near the best)"},
      {"Bezier", "cubic B-spline", "RTS smoother", "tangent-circle curve"},
      {"penalty function", "non-dominated sorting with crowding", "alpha-level comparison",
       "number of unfulfilled constraints"},
      {"penalty: linear, C=1000 | NSGA-II on (F, total violation) | alpha = t/T | count, then F",
       "penalty: linear, C=5000 | NSGA-II on (F, violated count) | alpha = sigmoid(t-T/2) | count, then violation",
       "penalty: sigmoid, C=1000 | feasible first, (F, total violation) | alpha = (t/T)^2 | count over 0.1, then F",
       "penalty: sigmoid, C=5000 | feasible first, (F, violated count) | alpha = (t/T)^3 | count over 0.1, then "
       "violation",
       "penalty: square, C=1000 | like 0, fronts by F | alpha = 1-0.99^t | feasible first, then F",
       "penalty: square, C=5000 | like 1, fronts by F | alpha = 1-0.95^t | feasible first, then violation (Deb)",
       "penalty: cube, C=1000 | like 2, fronts by F | alpha = sigmoid(10t/T-4) | within 0.1 first, then F",
       "penalty: cube, C=5000 | like 3, fronts by F | alpha = sigmoid(20t/T-4) | within 0.1 first, then violation"},
      {"0", "one individual (0.001)", "10 %", "20 %"},
      {"linear N-r", "square root sqrt(N-r)", "exponential (square) (N-r)^2", "reciprocal 1/(r+1)"},
      {"truncation", "tournament", "roulette wheel", "stochastic universal sampling"},
      {"truncation 0.9 | tournament 1 | RWS on fitness, no duplicates | SUS 2 pointers",
       "truncation 0.7 | tournament 2 | RWS on fitness, duplicates | SUS 3 pointers",
       "truncation 0.5 | tournament 3 | RWS on rank score, no duplicates | SUS 4 pointers",
       "truncation 0.3 | tournament 4 | RWS on rank score, duplicates | SUS 5 pointers"},
      {"n-point crossover", "uniform crossover", "arithmetic crossover", "PSO with CIPSO's c1/c2",
       "wolf-pack safari (mWPS)", "commensalism (MSOS)", "DE/rand/1", "DE/best/1"},
      {"nPX 1 cut | UX 0.5 | AX 0.6 | PSO 2.5/0.5 | safari N(0,.01 box), 0.25 dl | r~U(-1,1) | DE F .5 CR .9",
       "nPX 2 cuts | UX 0.6 | AX 0.7 | PSO 2.0/0.5 | safari N(0,.02 box), 0.5 dl | r~U(-.5,.5) | DE F .8 CR .9",
       "nPX 3 cuts | UX 0.7 | AX 0.8 | PSO 2.5/1.0 | safari N(0,.05 box), 1 dl | r~N(0,.5) | DE F .5 CR .3",
       "nPX 4 cuts | UX 0.8 | AX 0.9 | PSO 3.0/0.5 | safari U(+-.1 box), 0.5 dl | r~.2 Cauchy | DE F .9 CR .1"},
      {"keep one child", "keep both children"},
      {"non-uniform mutation", "uniform mutation", "Gaussian mutation", "Cauchy mutation", "PUS (CIPSO)", "SGWO",
       "CINF (collective information)", "none"},
      {"mutation p_m 0.05 | PUS a .01 box | SGWO P-AD all | CINF T=2",
       "mutation p_m 0.1 | PUS a .02 box | SGWO P-AD half | CINF T=3",
       "mutation p_m 0.02+0.1t/T | PUS a .05 box | SGWO Gbest-AD all | CINF T=5",
       "mutation p_m 0.05+0.2t/T | PUS a .1 box | SGWO Gbest-AD half | CINF T=8"},
      {"drop an explored child worse than before", "keep it"},
      {"generations", "running time"},
      {"20 gen | 2 ms", "40 gen | 5 ms", "60 gen | 10 ms", "80 gen | 20 ms", "100 gen | 50 ms", "150 gen | 100 ms",
       "200 gen | 200 ms", "500 gen | 500 ms"},
      {"none", "evolutionary stagnation", "population homogenisation", "goal achievement"},
      {"stagnation 3 | homogenisation 0.5 | goal 1.3", "stagnation 5 | homogenisation 0.6 | goal 1.2",
       "stagnation 10 | homogenisation 0.8 | goal 1.15", "stagnation 20 | homogenisation 0.9 | goal 1.1"},
      {"nothing", "reset", "kill", "adjust (re-initialise the worse half)"},
      {"similarity 0.80", "similarity 0.85", "similarity 0.90", "similarity 0.95"},
      {"no restart", "restart a population that stopped early"},
      {"panmictic mating", "cellular mating (ring neighbourhood)"},
      {"0", "10 %", "20 %", "30 %"},
      {"none", "greedy search", "random search", "heuristic search"},
      {"0", "0.00001 (one individual)", "0.1", "0.3"},
      {"0", "0.00001 (one individual)", "0.1", "0.3"},
      {"allow clones", "forbid clones"},
      {"1", "0.99", "0.95", "0.9"},
      {"off", "best, insert, 1 pass", "best, insert, 3 passes", "best, re-space, 1 pass", "best, shortcut, 1 pass",
       "top 10 %, insert, 1 pass", "top 10 %, shortcut, 3 passes", "top 10 %, insert + re-space + shortcut"},
  };
  return names.at(field);
}

std::string genome_reference_markdown() {
  std::string out =
      "# The 64-bit genome: reference\n\n"
      "Generated by `evoprog genome reference` from the code (`src/planner/genome.cpp`);\n"
      "`tests/unit/test_genome_reference.cpp` fails when this page and the code differ.\n"
      "As a string, bit 0 is the first character and each field is read most-significant\n"
      "bit first; as an integer (`0x...`), string bit i is integer bit 63 - i. Every one of\n"
      "the 2^64 values decodes to a working planner. Where a cell lists several operators\n"
      "separated by `|`, the value's meaning depends on the field before it (the sort,\n"
      "the selection, the exploitation or exploration operator, the ending criterion).\n"
      "The operators' formulas and sources: docs/model.md, docs/smoothers.md,\n"
      "docs/operators-sort-explore.md, docs/operators-exploit.md, docs/operators-other.md.\n\n"
      "| bits | token | meaning | value | means |\n|---|---|---|---|---|\n";
  const auto& fields = genome_fields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const auto& f = fields[i];
    const auto& v = genome_value_names(i);
    for (std::size_t k = 0; k < v.size(); ++k)
      out += fmt::format("| {} | {} | {} | {} | {} |\n",
                         k == 0 ? fmt::format("{}-{}", f.first_bit, f.first_bit + f.bits - 1) : "",
                         k == 0 ? fmt::format("`{}`", f.token) : "", k == 0 ? f.meaning : "", k, v[k]);
  }
  return out;
}

FixedFields parse_fixed_fields(const std::vector<std::string>& items) {
  FixedFields f;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw ConfigError(
          fmt::format("--fix '{}': expected FIELD=N, e.g. '#I=3' (fields as `genome explain` prints)", item));
    const std::string token = item.substr(0, eq), value = item.substr(eq + 1);
    const GenomeField* field = nullptr;
    std::string known;
    for (const auto& gf : genome_fields()) {
      if (token == gf.token) field = &gf;
      known += (known.empty() ? "" : ", ") + std::string(gf.token);
    }
    if (!field) throw ConfigError(fmt::format("--fix '{}': unknown field '{}' (fields: {})", item, token, known));
    const unsigned long max = (1UL << field->bits) - 1;
    std::size_t used = 0;
    unsigned long v = 0;
    try {
      v = std::stoul(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (value.empty() || used != value.size() || value[0] == '-' || v > max)
      throw ConfigError(
          fmt::format("--fix '{}': field {} takes a value number 0..{}, not '{}'", item, token, max, value));
    // Bit 0 of the genome is its most significant bit (field_value).
    const int shift = 64 - field->first_bit - field->bits;
    const std::uint64_t m = ((std::uint64_t{1} << field->bits) - 1) << shift;
    f.mask |= m;
    f.bits = (f.bits & ~m) | (static_cast<std::uint64_t>(v) << shift);
  }
  return f;
}

std::string fixed_fields_text(const FixedFields& f) {
  std::string out;
  for (const auto& gf : genome_fields()) {
    const int shift = 64 - gf.first_bit - gf.bits;
    const std::uint64_t m = ((std::uint64_t{1} << gf.bits) - 1) << shift;
    if ((f.mask & m) == 0) continue;
    out += fmt::format("{}{}={}", out.empty() ? "" : ", ", gf.token, (f.bits & m) >> shift);
  }
  return out;
}

std::string genome_explanation(std::uint64_t genome) {
  std::string out = fmt::format("genome {}\n       {}\n", genome_to_hex(genome), genome_to_string(genome));
  const auto& fields = genome_fields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const auto& f = fields[i];
    const unsigned v = field_value(genome, f);
    out += fmt::format("  bits {:>2}-{:<2} {:<14} = {:<2} {}: {}\n", f.first_bit, f.first_bit + f.bits - 1, f.token, v,
                       f.meaning, genome_value_names(i)[v]);
  }
  return out;
}

}  // namespace evoprog
