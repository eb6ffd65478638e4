#pragma once
// Reads the parameters a plug-in visits (core/param_visitor.h) from a configuration: each key under one
// prefix (world.<generator>., train.<group>.), keeping its default where the config does not set it, and
// recording the value in the resolved config as every ConfigTree read does.
#include <string>
#include <utility>

#include "explore/core/param_visitor.h"
#include "explore/experiment/config_tree.h"

namespace explore {

class ConfigParamReader : public ParamVisitor {
 public:
  ConfigParamReader(ConfigTree& tree, std::string prefix) : tree_(tree), prefix_(std::move(prefix)) {}
  void operator()(const char* key, double& value) override { value = tree_.get_double(prefix_ + key, value); }
  void operator()(const char* key, int& value) override { value = tree_.get_int(prefix_ + key, value); }
  void operator()(const char* key, std::string& value) override { value = tree_.get_string(prefix_ + key, value); }

 private:
  ConfigTree& tree_;
  std::string prefix_;
};

}  // namespace explore
