#pragma once
/// @file
/// What a controller worked out at reset() that a reader of the report should see (an lti
/// controller's discrete poles and zeros, its stability, DC gain, order). A mixin beside
/// Controller, not a member of it, so that Controller's layout, and the plugin ABI, stay as
/// they are: the runner asks for it with dynamic_cast, and writes it as the run's
/// "controller_record" (docs/report-schema.md).

#include <nlohmann/json.hpp>

namespace ctrlbench {

class RecordsConfiguration {
 public:
  virtual ~RecordsConfiguration() = default;
  /// The record of the last reset(); null before any.
  virtual nlohmann::json configuration_record() const = 0;
};

}  // namespace ctrlbench
