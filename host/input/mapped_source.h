// Any source with the input mapping (mapping.h) applied to its motion.
#pragma once

#include <memory>

#include "host/input/mapping.h"
#include "host/input/source.h"

namespace ballmouse::input {

class MappedSource : public Source {
 public:
  MappedSource(std::unique_ptr<Source> source, const InputMapping& mapping);

  std::string describe() const override { return source_->describe(); }
  bool poll(std::vector<InputEvent>& out) override;
  bool wait(std::vector<InputEvent>& out, std::chrono::milliseconds timeout) override;

 private:
  void map_from(std::vector<InputEvent>& out, std::size_t first);

  std::unique_ptr<Source> source_;
  InputMapper mapper_;
};

}  // namespace ballmouse::input
