#include "mapped_source.h"

namespace ballmouse::input {

MappedSource::MappedSource(std::unique_ptr<Source> source, const InputMapping& mapping)
    : source_(std::move(source)), mapper_(mapping) {}

void MappedSource::map_from(std::vector<InputEvent>& out, std::size_t first) {
  for (std::size_t i = first; i < out.size(); ++i)
    mapper_.apply(out[i]);
}

bool MappedSource::poll(std::vector<InputEvent>& out) {
  const std::size_t first = out.size();
  const bool more = source_->poll(out);
  map_from(out, first);
  return more;
}

bool MappedSource::wait(std::vector<InputEvent>& out, std::chrono::milliseconds timeout) {
  const std::size_t first = out.size();
  const bool more = source_->wait(out, timeout);
  map_from(out, first);
  return more;
}

}  // namespace ballmouse::input
