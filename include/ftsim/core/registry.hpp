#pragma once
// A name -> factory table (registries, not if-chains). Modules register their factories with a
// static Registrar object; ftsim_lib is an OBJECT library so every registration is linked.
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ftsim/core/error.hpp"
#include "ftsim/core/nearest_name.hpp"

namespace ftsim {

template <class Factory>
class Registry {
 public:
  static Registry& instance() {
    static Registry r;
    return r;
  }
  void add(const std::string& key, Factory f) { table_[key] = std::move(f); }
  bool has(const std::string& key) const { return table_.count(key) != 0; }
  /// The factory for `key`; InputError naming `what`, the key and the known keys if absent.
  const Factory& get(const std::string& key, const std::string& what,
                     const SourceLocation& where = {}) const {
    auto it = table_.find(key);
    if (it == table_.end()) {
      std::string known;
      std::set<std::string> names;
      for (const auto& [k, v] : table_) {
        known += (known.empty() ? "" : ", ") + k;
        names.insert(k);
      }
      throw InputError(where, "unknown " + what + " '" + key + "'" +
                                  text::did_you_mean(key, names) + " (known: " + known + ")");
    }
    return it->second;
  }
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& [key, v] : table_) k.push_back(key);
    return k;
  }

 private:
  std::map<std::string, Factory> table_;
};

template <class Factory>
struct Registrar {
  Registrar(const std::string& key, Factory f) {
    Registry<Factory>::instance().add(key, std::move(f));
  }
};

}  // namespace ftsim
