#include "kinegen/generator/program.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <set>

namespace kinegen::gen {

using GiNaC::ex;

namespace {

bool is_trivial(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e)) return true;
  return GiNaC::is_a<GiNaC::mul>(e) && e.nops() == 2 && GiNaC::is_a<GiNaC::symbol>(e.op(0)) && e.op(1).is_equal(-1);
}

// Visits every symbol occurrence (with multiplicity) in e.
void for_each_symbol(const ex& e, const std::function<void(const ex&)>& visit) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    visit(e);
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) for_each_symbol(e.op(i), visit);
}

}  // namespace

ex Program::name(const ex& e) {
  if (is_trivial(e)) return e;
  if (auto it = memo_.find(e); it != memo_.end()) return it->second;
  if (auto it = memo_.find(-e); it != memo_.end()) return -it->second;
  GiNaC::symbol t("t" + std::to_string(next_++));
  assignments_.push_back({t, e});
  memo_.emplace(e, t);
  return t;
}

void Program::output(Place target, const ex& value) { outputs_.push_back({std::move(target), value}); }

void Program::finish(const std::string& prefix) {
  std::map<ex, int, GiNaC::ex_is_less> uses;
  std::set<ex, GiNaC::ex_is_less> temporaries;
  for (const Assignment& a : assignments_) temporaries.insert(a.lhs);

  // Liveness, from the outputs backwards.
  std::set<ex, GiNaC::ex_is_less> live;
  auto mark = [&](const ex& s) {
    if (temporaries.count(s)) live.insert(s);
  };
  for (const Output& o : outputs_) for_each_symbol(o.value, mark);
  for (auto it = assignments_.rbegin(); it != assignments_.rend(); ++it) {
    if (live.count(it->lhs)) for_each_symbol(it->rhs, mark);
  }
  std::vector<Assignment> kept;
  for (const Assignment& a : assignments_) {
    if (live.count(a.lhs)) kept.push_back(a);
  }

  auto count = [&](const ex& s) {
    if (temporaries.count(s)) ++uses[s];
  };
  for (const Assignment& a : kept) for_each_symbol(a.rhs, count);
  for (const Output& o : outputs_) for_each_symbol(o.value, count);

  // Inline temporaries used exactly once (in program order, so the map only
  // ever holds already-inlined right-hand sides).
  GiNaC::exmap inline_map;
  std::vector<Assignment> result;
  for (Assignment a : kept) {
    if (!inline_map.empty()) a.rhs = a.rhs.subs(inline_map, GiNaC::subs_options::no_pattern);
    if (uses[a.lhs] == 1) {
      inline_map[a.lhs] = a.rhs;
    } else {
      result.push_back(a);
    }
  }
  for (Output& o : outputs_) {
    if (!inline_map.empty()) o.value = o.value.subs(inline_map, GiNaC::subs_options::no_pattern);
  }

  // Renumber <prefix>0, <prefix>1, ... in order of appearance.
  GiNaC::exmap rename;
  for (std::size_t i = 0; i < result.size(); ++i) {
    GiNaC::symbol t(prefix + std::to_string(i));
    rename[result[i].lhs] = t;
    result[i].lhs = t;
  }
  for (Assignment& a : result) a.rhs = a.rhs.subs(rename, GiNaC::subs_options::no_pattern);
  for (Output& o : outputs_) o.value = o.value.subs(rename, GiNaC::subs_options::no_pattern);
  assignments_ = std::move(result);
  memo_.clear();
}

SymTransform SymTransform::identity() {
  SymTransform t;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.R[i][j] = i == j ? 1 : 0;
    t.p[i] = 0;
  }
  return t;
}

ex exact(double value) {
  if (value == 0) return 0;
  int exponent = 0;
  const double mantissa = std::frexp(value, &exponent);  // value = mantissa * 2^exponent
  const long long integer = static_cast<long long>(std::ldexp(mantissa, 53));
  return GiNaC::numeric(integer) * GiNaC::pow(GiNaC::numeric(2), exponent - 53);
}

SymTransform exact(const Eigen::Isometry3d& transform) {
  SymTransform t;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.R[i][j] = exact(transform.linear()(i, j));
    t.p[i] = exact(transform.translation()[i]);
  }
  return t;
}

SymTransform compose(Program& program, const SymTransform& a, const SymTransform& b) {
  SymTransform r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.R[i][j] = program.name(a.R[i][0] * b.R[0][j] + a.R[i][1] * b.R[1][j] + a.R[i][2] * b.R[2][j]);
    }
    r.p[i] = program.name(a.R[i][0] * b.p[0] + a.R[i][1] * b.p[1] + a.R[i][2] * b.p[2] + a.p[i]);
  }
  return r;
}

}  // namespace kinegen::gen
