// Model::clone: a copy of the compiled tables whose blocks are clones, with
// the tapes' block calls pointed at them.
#include <unordered_map>

#include "interpreter/compile/model.hpp"
#include "interpreter/system/block.hpp"

namespace clyde::interp {

std::shared_ptr<const Model> Model::clone() const {
  auto c = std::make_shared<Model>(*this);
  std::unordered_map<const Block*, size_t> index;
  for (size_t b = 0; b < blocks_.size(); ++b) {
    index.emplace(blocks_[b].block.get(), b);
    c->blocks_[b].block = blocks_[b].block->clone();
  }
  // Every call runs a unit of one of the blocks, with that block's slots.
  for (BlockCall& call : c->calls_) {
    const BlockInstance& bi = c->blocks_[index.at(call.block)];
    call.block = bi.block.get();
    call.slots = bi.slots.data();
  }
  for (Tape* t : {&c->per_run_, &c->rhs_, &c->rest_}) t->calls = &c->calls_;
  for (EventSegment& seg : c->events_) seg.tape.calls = &c->calls_;
  for (WhenEvent& w : c->whens_) w.tape.calls = &c->calls_;
  return c;
}

}  // namespace clyde::interp
