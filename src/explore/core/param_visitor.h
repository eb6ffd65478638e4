#pragma once
// ParamVisitor: walks a plug-in's parameters, each once with its config key, so that a plug-in lists its
// parameters in one place and reading the config, recording the resolved values and setting one by
// name are written once against this. The generators' parameters (world/generator.h, under
// world.<generator>.*) and the regressors' parameter groups (learn/regressor.h, under train.<group>.*)
// are visited with it; experiment/config_params.h reads either from a configuration.
#include <string>

namespace explore {

class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  virtual void operator()(const char* key, double& value) = 0;
  virtual void operator()(const char* key, int& value) = 0;
  virtual void operator()(const char* key, std::string& value) = 0;
};

}  // namespace explore
