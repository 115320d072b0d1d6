// Study options: defaults merged with the given keys, unknown keys refused (internal to studies).
#pragma once
#include <string>

#include "sim/dz/commands.hpp"
#include "sim/lib/json_fields.hpp"

namespace dz::sim {

class StudyConfig {
 public:
  StudyConfig(std::string study, const Json& given) : study_(std::move(study)), given_(given) {
    if (!given_.is_object()) throw cli::UsageError(study_ + ": options must be an object");
  }
  template <class T>
  T get(const std::string& key, T fallback) {
    T v = fallback;
    if (given_.contains(key)) {
      try {
        v = given_.at(key).get<T>();
      } catch (const nlohmann::json::exception&) {
        throw cli::UsageError(study_ + ": option " + key + " has the wrong type");
      }
    }
    used_[key] = v;
    return v;
  }
  // The complete config (every key with its value); throws on a key no option read.
  Json finish() const {
    for (auto it = given_.begin(); it != given_.end(); ++it)
      if (!used_.contains(it.key())) throw cli::UsageError(study_ + ": unknown option " + it.key());
    return used_;
  }

 private:
  std::string study_;
  Json given_;
  Json used_ = Json::object();
};

}  // namespace dz::sim
