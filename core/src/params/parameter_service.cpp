#include "swiftlet/params/parameter_service.h"

namespace swiftlet {

namespace {
// A table string into a message field, cut to fit (the table's texts fit: a test checks).
template <std::size_t N>
void copy_text(char (&dst)[N], const char* src) {
  std::size_t n = 0;
  for (; src[n] != '\0' && n + 1 < N; ++n) dst[n] = src[n];
  dst[n] = '\0';
}
}  // namespace

void ParameterUpdates::publish(const ParameterTable& table) {
  channel_.published.write(table);
  published_version_ = table.version();
}

void ParameterUpdates::apply(ParameterTable& table, bool disarmed, int budget) {
  constexpr int kMaxBudget = 8;
  ParamChangeResult results[kMaxBudget];
  int n = 0;
  // A change is taken only when its result has room: none is ever lost.
  const std::size_t room = channel_.results.writable();
  const int limit =
      static_cast<int>(room < static_cast<std::size_t>(kMaxBudget) ? room : kMaxBudget);
  ParamChange c;
  while (n < budget && n < limit && channel_.changes.pop(c)) {
    const bool refused = param_def(c.id).boot_only && !disarmed && c.value != table.stored(c.id);
    const ParamError e = refused ? ParamError::kBootOnlyArmed : table.set(c.id, c.value);
    results[n++] = {c.id, e, table.stored(c.id), table.get(c.id)};
  }
  // One copy of the table per step at most, published before the results, so a read answered
  // after a result sees the change. (Changes made by the platform are published too.)
  if (table.version() != published_version_) publish(table);
  for (int i = 0; i < n; ++i) channel_.results.push(results[i]);
}

namespace {
link::ParamValueMessage describe(int index, float stored, float running, ParamError result) {
  const auto id = static_cast<ParamId>(index);
  const ParamDef& d = param_def(id);
  link::ParamValueMessage v;
  v.count = static_cast<std::uint16_t>(kParamCount);
  v.index = static_cast<std::uint16_t>(index);
  link::copy_name(v.name, d.name);
  v.value = stored;
  v.running = running;
  v.boot_only = d.boot_only;
  v.type = d.type;
  v.result = result;
  v.default_value = d.default_value;
  v.min = d.min;
  v.max = d.max;
  copy_text(v.unit, d.unit);
  copy_text(v.description, d.description);
  return v;
}
}  // namespace

link::ParamValueMessage describe_parameter(const ParameterTable& table, int index,
                                           ParamError result) {
  const auto id = static_cast<ParamId>(index);
  return describe(index, table.stored(id), table.get(id), result);
}

link::ParamValueMessage describe_parameter(const ParamChangeResult& change) {
  return describe(static_cast<int>(change.id), change.stored, change.running, change.result);
}

void ParameterService::refresh() {
  if (channel_.published.read(table_)) has_table_ = true;
}

void ParameterService::answer(int index, ParamError result) {
  replies_.push(describe_parameter(table_, index, result));
}

bool ParameterService::serve(const link::ParamRequest& r) {
  if (!replies_.can_push()) return false;
  const int index = r.index != 0xFFFF ? static_cast<int>(r.index) : find_param(r.name);
  const bool known = index >= 0 && index < kParamCount;
  if (known && r.kind == link::ParamRequest::Kind::kSet) {
    if (!channel_.changes.push({static_cast<ParamId>(index), r.value})) return false;
    ++in_flight_;
    return true;
  }
  // Answered here and now, so only after the answers to the writes before it.
  if (in_flight_ > 0) return false;
  if (!known) {
    link::ParamValueMessage v;  // unknown: the reply carries the name asked for and the error
    v.count = static_cast<std::uint16_t>(kParamCount);
    v.index = 0xFFFF;
    link::copy_name(v.name, r.name[0] != '\0' ? r.name : "?");
    v.result = ParamError::kUnknownName;
    replies_.push(v);
    return true;
  }
  if (!has_table_) return false;  // the control side has not started yet
  answer(index, ParamError::kOk);
  return true;
}

void ParameterService::poll() {
  ParamChangeResult result;
  while (replies_.can_push() && channel_.results.pop(result)) {
    --in_flight_;
    replies_.push(describe_parameter(result));  // the values this change left
  }
  refresh();
  for (;;) {
    if (!holding_) {
      if (!requests_.pop(held_)) return;
      holding_ = true;
    }
    if (!serve(held_)) return;
    holding_ = false;
  }
}

}  // namespace swiftlet
