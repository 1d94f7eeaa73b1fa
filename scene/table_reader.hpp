#pragma once
// Reads one TOML table with location-aware errors: every value read is checked
// for type and range, and finish() reports the keys nobody read, suggesting
// the nearest known one. Every key read is one of the key table's
// (scene/scene_keys.hpp), whose type, default and range it takes; reading a
// key the table lacks is a programming error (std::logic_error).

#include <toml++/toml.h>

#include <Eigen/Core>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scene/scene_error.hpp"  // IWYU pragma: export (what a reader throws)

namespace swish {

struct SceneKey;
enum class KeyType : int;

// What every reader of one document shares: file name, which key paths
// came from --set (for messages), and the mistakes found so far. A reader
// goes on past a mistake, as a compiler does: a value it cannot take is
// noted and its default used, so that one run reports every mistake of a
// file (up to kMaxErrors).
struct ReadContext {
  static constexpr std::size_t kMaxErrors = 20;
  std::string file;
  std::map<std::string, std::string> overridden;  // key path -> "--set ..."
  // The "--set ..." that gave this key path (or a table holding it), or null.
  const std::string* override_of(const std::string& key_path) const;
  // Notes a mistake (each of the error's lines).
  void note(const SceneError& e) const;
  std::size_t error_count() const { return errors_.size() + dropped_; }
  // Runs `part`; a SceneError it throws is noted and the run goes on.
  template <typename F>
  void collect(F&& part) const {
    try {
      part();
    } catch (const SceneError& e) {
      note(e);
    }
  }
  // Throws every mistake noted (none: returns).
  void throw_noted() const;

 private:
  mutable std::vector<std::string> errors_;
  mutable std::size_t dropped_ = 0;
};

// Accepted range of a number; NaN and infinities are never accepted, and no
// number beyond +-kLimit.
struct Range {
  static constexpr double kLimit = 1e300;
  double lo = -kLimit, hi = kLimit;
  bool lo_open = false, hi_open = false;  // open bounds exclude the end
  static Range positive() { return {0.0, kLimit, true, false}; }
  static Range non_negative() { return {0.0, kLimit, false, false}; }
  static Range unit() { return {0.0, 1.0, false, false}; }
  static Range any() { return {}; }
  bool contains(double v) const;
  std::string describe() const;
  // What `v` (outside the range) breaks: "positive", "at most 1e+300", ...
  std::string violated_by(double v) const;
};

class TableReader {
 public:
  TableReader(const toml::table& t, std::string path, const ReadContext& ctx);

  // The key's value, or the table's default.
  double number(const std::string& key);
  int integer(const std::string& key);
  bool boolean(const std::string& key);
  std::string choice(const std::string& key);
  Eigen::Vector3d vec3(const std::string& key);
  std::vector<std::string> strings(const std::string& key);
  // The key's value, or `def`: for keys whose default depends on the scene
  // (the table describes it in words).
  double number(const std::string& key, double def);
  std::string text(const std::string& key, const std::string& def);
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& def);
  // An array of n numbers (the shape decides n; 0: as many as the key
  // allows; empty `def`: required); strings from `allowed` (the shape's own
  // choices; empty: any).
  std::vector<double> numbers(const std::string& key, const std::vector<double>& def, std::size_t n);
  std::vector<std::string> strings(const std::string& key, const std::vector<std::string>& def,
                                   const std::vector<std::string>& allowed);
  // Reads the key if present, as its table entry's type, and drops the
  // value: a key that does nothing here is still checked (and warned of).
  void check(const std::string& key);
  // A sub-table; nullopt when absent. Marks the key read.
  std::optional<TableReader> table(const std::string& key);
  // An array of tables ([[key]]).
  std::vector<TableReader> tables(const std::string& key);
  bool has(const std::string& key) const { return t_.contains(key); }

  // Notes every key that was never read.
  void finish() const;

  // "file:line:col: " for a node (or "--set k=v: " when --set put it there).
  std::string where(const toml::node* n, const std::string& key) const;
  std::string where_table() const;
  // "file:line:col: " (or "--set ...: ") of a key present, else "".
  std::string location(const std::string& key) const { return has(key) ? where(t_.get(key), key) : ""; }
  // A mistake in the key's value: fail() stops the reader's part of the
  // scene (what follows depends on it); error() notes it and goes on.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  void error(const std::string& key, const std::string& message) const;
  const ReadContext& context() const { return ctx_; }
  const std::string& path() const { return path_; }

 private:
  const toml::node* get(const std::string& key);
  // The key table's entry for `key` of this table; throws std::logic_error
  // when there is none or its type is not `type`.
  const SceneKey& spec(const std::string& key, KeyType type) const;
  std::vector<double> read_numbers(const std::string& key, const std::vector<double>& def, std::size_t min_n,
                                   std::size_t max_n, Range range);
  std::vector<std::string> read_strings(const std::string& key, const std::vector<std::string>& def,
                                        const std::vector<std::string>& allowed);
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  double read_number(const toml::node& n, const std::string& key, Range range) const;
  // read(), or `fallback` when it throws (the mistake noted).
  template <typename T, typename F>
  T recover(F&& read, T fallback) const {
    try {
      return read();
    } catch (const SceneError& e) {
      ctx_.note(e);
      return fallback;
    }
  }
  const toml::table& t_;
  std::string path_;
  const ReadContext& ctx_;
  std::set<std::string> read_;
};

}  // namespace swish
