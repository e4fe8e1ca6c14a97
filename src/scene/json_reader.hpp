#pragma once
/// \file
/// Reading a JSON object field by field with errors that name the field's path (`energies[2].model`), the bad
/// value and what would be valid; keys that no reader asked for are errors too (finish()), so a typo in a scene
/// never silently becomes a default.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace bendlab {

/// At most `max_chars` characters of `value` as JSON, nested values beyond depth 3 written "…" and a long text cut
/// with "…": what an error message quotes of a bad value. Never recursive beyond that depth, so a value nested
/// 100 000 deep cannot overflow the stack (a full dump() of it did).
std::string json_excerpt(const nlohmann::json& value, std::size_t max_chars = 80);

/// The deepest nesting of arrays and objects a scene document may have (a scene needs 4); parse_scene_text
/// refuses deeper text before parsing it.
inline constexpr int kMaxJsonDepth = 64;

class JsonObject {
 public:
  /// `value` must be a JSON object (else ParameterError naming `path`); `path` is how errors name it ("" for
  /// the document root).
  JsonObject(const nlohmann::json& value, std::string path);

  const std::string& path() const { return path_; }
  /// The path of a member, e.g. "solver.max_iterations".
  std::string path_of(const std::string& key) const;
  bool has(const std::string& key) const;

  /// A finite number in [min, max] (open at an end when the flag says so); `fallback` when the key is absent,
  /// an error when it is absent and there is no fallback.
  double number(const std::string& key, std::optional<double> fallback, double min = -1e300, double max = 1e300,
                bool open_min = false, bool open_max = false);
  std::optional<double> optional_number(const std::string& key, double min = -1e300, double max = 1e300,
                                        bool open_min = false, bool open_max = false);
  /// An integer in [min, max].
  int integer(const std::string& key, std::optional<int> fallback, int min, int max);
  bool boolean(const std::string& key, bool fallback);
  /// A string; when `choices` is not empty it must be one of them (the error lists them).
  std::string string(const std::string& key, std::optional<std::string> fallback,
                     const std::vector<std::string>& choices = {});
  /// An array of `size` finite numbers.
  Eigen::VectorXd vector(const std::string& key, int size, std::optional<Eigen::VectorXd> fallback);
  /// An array of integers in [min, max].
  std::vector<int> integers(const std::string& key, int min, int max);
  /// A member object (absent → std::nullopt).
  std::optional<JsonObject> object(const std::string& key);
  /// A member array of objects (absent → empty).
  std::vector<JsonObject> objects(const std::string& key);
  /// The raw member (marks it read), or null when absent.
  const nlohmann::json& raw(const std::string& key);

  /// Throws ParameterError naming every key that was not read, and the keys that would have been valid.
  void finish() const;

  /// The ParameterError for `key`: "<path>: <message>".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  const nlohmann::json* lookup(const std::string& key);
  const nlohmann::json& value_;
  std::string path_;
  std::vector<std::string> read_;
};

}  // namespace bendlab
