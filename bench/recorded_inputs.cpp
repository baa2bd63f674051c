#include "bench/recorded_inputs.hpp"

#include <algorithm>

namespace ctrlbench {
namespace {

// Passes everything through to the wrapped controller and keeps a sample every `stride`.
class Recorder final : public Controller {
 public:
  Recorder(Controller& inner, long long stride, std::size_t capacity) : inner_(inner), stride_(stride) {
    samples_.reserve(capacity);
  }
  void reset(const NominalModel& m, double Ts) override { inner_.reset(m, Ts); }
  double step(const Sample& s) noexcept override {
    if (countdown_-- == 0 && samples_.size() < samples_.capacity()) {
      samples_.push_back(s);
      countdown_ = stride_ - 1;
    }
    return inner_.step(s);
  }
  std::vector<Sample> take() { return std::move(samples_); }

 private:
  Controller& inner_;
  long long stride_;
  long long countdown_ = 0;
  std::vector<Sample> samples_;
};

}  // namespace

std::vector<Sample> record_inputs(SampledPlant& plant, Controller& controller, const Reference& reference,
                                  const SimConfig& config, std::size_t max_samples) {
  const long long steps = step_count(config, reference);
  const long long stride = std::max(1LL, (steps + static_cast<long long>(max_samples) - 1) /
                                             static_cast<long long>(max_samples));
  Recorder recorder(controller, stride, max_samples);
  SimConfig quiet = config;
  quiet.decimation = static_cast<int>(std::min<long long>(steps, 1'000'000'000));
  simulate(plant, recorder, reference, quiet);
  return recorder.take();
}

}  // namespace ctrlbench
