#include <bendlab/scene/json_reader.hpp>

#include <algorithm>
#include <cmath>

#include <bendlab/common/error.hpp>

namespace bendlab {

namespace {
std::string type_name(const nlohmann::json& v) { return v.type_name(); }

// Appends `v` to `out` until `out` holds `budget` characters; containers deeper than `depth` become "…".
void append_excerpt(const nlohmann::json& v, int depth, std::size_t budget, std::string& out) {
  if (out.size() >= budget) return;
  if (v.is_array() || v.is_object()) {
    const bool array = v.is_array();
    out += array ? '[' : '{';
    if (depth <= 0) {
      out += v.empty() ? "" : "…";
    } else {
      bool first = true;
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (out.size() >= budget) {
          out += ", …";
          break;
        }
        if (!first) out += ", ";
        first = false;
        if (!array) out += nlohmann::json(it.key()).dump() + ": ";
        append_excerpt(*it, depth - 1, budget, out);
      }
    }
    out += array ? ']' : '}';
    return;
  }
  const std::string text = v.dump();  // a scalar: its text is as long as the input's
  out += text.size() > budget ? text.substr(0, budget) + "…" : text;
}

std::string range_text(double min, double max, bool open_min, bool open_max) {
  std::string text = open_min ? "(" : "[";
  text += min <= -1e300 ? "-inf" : detail::concat(min);
  text += ", ";
  text += max >= 1e300 ? "inf" : detail::concat(max);
  text += open_max ? ")" : "]";
  return text;
}
}  // namespace

std::string json_excerpt(const nlohmann::json& value, std::size_t max_chars) {
  std::string out;
  append_excerpt(value, 3, max_chars, out);
  if (out.size() > max_chars + 8) out = out.substr(0, max_chars) + "…";
  return out;
}

JsonObject::JsonObject(const nlohmann::json& value, std::string path) : value_(value), path_(std::move(path)) {
  if (!value_.is_object())
    throw ParameterError(detail::concat(path_.empty() ? "scene" : path_, ": expected a JSON object, got ",
                                        type_name(value_)));
}

std::string JsonObject::path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

bool JsonObject::has(const std::string& key) const { return value_.contains(key); }

void JsonObject::fail(const std::string& key, const std::string& message) const {
  throw ParameterError(detail::concat(key.empty() ? (path_.empty() ? "scene" : path_) : path_of(key), ": ",
                                      message));
}

const nlohmann::json* JsonObject::lookup(const std::string& key) {
  if (std::find(read_.begin(), read_.end(), key) == read_.end()) read_.push_back(key);
  const auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

const nlohmann::json& JsonObject::raw(const std::string& key) {
  static const nlohmann::json null;
  const nlohmann::json* v = lookup(key);
  return v ? *v : null;
}

std::optional<double> JsonObject::optional_number(const std::string& key, double min, double max, bool open_min,
                                                  bool open_max) {
  const nlohmann::json* v = lookup(key);
  if (!v) return std::nullopt;
  if (!v->is_number()) fail(key, detail::concat("expected a number, got ", type_name(*v), " ", json_excerpt(*v)));
  const double x = v->get<double>();
  const bool below = open_min ? !(x > min) : !(x >= min);
  const bool above = open_max ? !(x < max) : !(x <= max);
  if (!std::isfinite(x) || below || above)
    fail(key, detail::concat(json_excerpt(*v), " is outside the valid range ", range_text(min, max, open_min, open_max)));
  return x;
}

double JsonObject::number(const std::string& key, std::optional<double> fallback, double min, double max,
                          bool open_min, bool open_max) {
  if (const auto x = optional_number(key, min, max, open_min, open_max)) return *x;
  if (!fallback) fail(key, "missing (a number in " + range_text(min, max, open_min, open_max) + " is required)");
  return *fallback;
}

int JsonObject::integer(const std::string& key, std::optional<int> fallback, int min, int max) {
  const nlohmann::json* v = lookup(key);
  if (!v) {
    if (!fallback) fail(key, detail::concat("missing (an integer in [", min, ", ", max, "] is required)"));
    return *fallback;
  }
  if (!v->is_number_integer()) fail(key, detail::concat("expected an integer, got ", type_name(*v), " ", json_excerpt(*v)));
  // An unsigned integer above LLONG_MAX (18446744073709551615) would read as a negative long long: compare it,
  // and quote it, as written.
  const bool huge = v->is_number_unsigned() && v->get<unsigned long long>() > static_cast<unsigned long long>(max);
  const long long x = huge ? 0 : v->get<long long>();
  if (huge || x < min || x > max)
    fail(key, detail::concat(json_excerpt(*v), " is outside the valid range [", min, ", ", max, "]"));
  return static_cast<int>(x);
}

bool JsonObject::boolean(const std::string& key, bool fallback) {
  const nlohmann::json* v = lookup(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, detail::concat("expected true or false, got ", json_excerpt(*v)));
  return v->get<bool>();
}

std::string JsonObject::string(const std::string& key, std::optional<std::string> fallback,
                               const std::vector<std::string>& choices) {
  const nlohmann::json* v = lookup(key);
  if (!v) {
    if (!fallback) fail(key, "missing (a string is required)");
    return *fallback;
  }
  if (!v->is_string()) fail(key, detail::concat("expected a string, got ", type_name(*v), " ", json_excerpt(*v)));
  const std::string s = v->get<std::string>();
  if (!choices.empty() && std::find(choices.begin(), choices.end(), s) == choices.end()) {
    std::string valid;
    for (const std::string& c : choices) valid += (valid.empty() ? "" : ", ") + c;
    fail(key, detail::concat("\"", s, "\" is not valid; valid: ", valid));
  }
  return s;
}

Eigen::VectorXd JsonObject::vector(const std::string& key, int size, std::optional<Eigen::VectorXd> fallback) {
  const nlohmann::json* v = lookup(key);
  if (!v) {
    if (!fallback) fail(key, detail::concat("missing (an array of ", size, " numbers is required)"));
    return *fallback;
  }
  if (!v->is_array() || static_cast<int>(v->size()) != size)
    fail(key, detail::concat("expected an array of ", size, " numbers, got ", json_excerpt(*v)));
  Eigen::VectorXd out(size);
  for (int i = 0; i < size; ++i) {
    const nlohmann::json& e = (*v)[i];
    if (!e.is_number() || !std::isfinite(e.get<double>()))
      fail(key, detail::concat("entry ", i, " is ", json_excerpt(e), ", expected a finite number"));
    out[i] = e.get<double>();
  }
  return out;
}

std::vector<int> JsonObject::integers(const std::string& key, int min, int max) {
  const nlohmann::json* v = lookup(key);
  if (!v) return {};
  if (!v->is_array()) fail(key, detail::concat("expected an array of integers, got ", json_excerpt(*v)));
  std::vector<int> out;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const nlohmann::json& e = (*v)[i];
    const bool huge = e.is_number_unsigned() && e.get<unsigned long long>() > static_cast<unsigned long long>(max);
    if (!e.is_number_integer() || huge || e.get<long long>() < min || e.get<long long>() > max)
      fail(key, detail::concat("entry ", i, " is ", json_excerpt(e), ", expected an integer in [", min, ", ", max, "]"));
    out.push_back(e.get<int>());
  }
  return out;
}

std::optional<JsonObject> JsonObject::object(const std::string& key) {
  const nlohmann::json* v = lookup(key);
  if (!v) return std::nullopt;
  return JsonObject(*v, path_of(key));
}

std::vector<JsonObject> JsonObject::objects(const std::string& key) {
  const nlohmann::json* v = lookup(key);
  if (!v) return {};
  if (!v->is_array()) fail(key, detail::concat("expected an array of objects, got ", type_name(*v)));
  std::vector<JsonObject> out;
  for (std::size_t i = 0; i < v->size(); ++i) out.emplace_back((*v)[i], detail::concat(path_of(key), "[", i, "]"));
  return out;
}

void JsonObject::finish() const {
  std::string unknown, valid;
  for (const auto& [key, v] : value_.items())
    if (std::find(read_.begin(), read_.end(), key) == read_.end()) unknown += (unknown.empty() ? "" : ", ") + key;
  if (unknown.empty()) return;
  for (const std::string& key : read_) valid += (valid.empty() ? "" : ", ") + key;
  throw ParameterError(detail::concat(path_.empty() ? "scene" : path_, ": unknown key(s) ", unknown,
                                      "; valid keys here: ", valid));
}

}  // namespace bendlab
