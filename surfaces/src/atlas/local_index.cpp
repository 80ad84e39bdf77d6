#include "atlas/local_index.hpp"

namespace texgen::surfaces::detail {

namespace {

struct ThreadSlots {
  std::vector<std::int32_t> slots;  // all -1 while not taken
  bool taken = false;
};

thread_local ThreadSlots thread_slots;

}  // namespace

LocalIndex::LocalIndex(const AtlasFaces& table, const std::vector<std::uint32_t>& faces)
    : faces_(faces), shared_(!thread_slots.taken) {
  if (shared_) {
    thread_slots.taken = true;
    slots_ = &thread_slots.slots;
    if (slots_->size() < table.faces.size()) slots_->resize(table.faces.size(), -1);
  } else {
    own_.assign(table.faces.size(), -1);
    slots_ = &own_;
  }
  for (std::size_t i = 0; i < faces.size(); ++i) (*slots_)[faces[i]] = static_cast<std::int32_t>(i);
}

LocalIndex::~LocalIndex() {
  if (!shared_) return;
  for (const std::uint32_t f : faces_) (*slots_)[f] = -1;
  thread_slots.taken = false;
}

}  // namespace texgen::surfaces::detail
