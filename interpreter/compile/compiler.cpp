#include "interpreter/compile/compiler.hpp"

#include <bit>
#include <cassert>

#include "interpreter/ops/builtins.hpp"

namespace clyde::interp {

void fuse_sin_cos(std::vector<Instr>& code);
void fuse_pairs(std::vector<Instr>& code, const std::vector<char>& temporary,
                const std::vector<Mode>& modes);

uint32_t SlotTable::add(double initial, Variability v) {
  initial_.push_back(initial);
  variability_.push_back(v);
  return static_cast<uint32_t>(initial_.size() - 1);
}

uint32_t SlotTable::constant(double value) {
  const uint64_t bits = std::bit_cast<uint64_t>(value);
  auto it = constants_.find(bits);
  if (it != constants_.end()) return it->second;
  const uint32_t s = add(value, Variability::Const);
  constants_.emplace(bits, s);
  return s;
}

void Compiler::begin(bool lock_modes) {
  lock_modes_ = lock_modes;
  initial_phase_ = false;
  current_.clear();
  current_values_.clear();
}

void Compiler::begin_initial() {
  lock_modes_ = false;
  initial_phase_ = true;
}

Tape Compiler::finish() {
  Tape t;
  fuse_sin_cos(current_);
  fuse_pairs(current_, temporary_, modes_);
  t.code = std::move(current_);
  t.seal();
  current_.clear();
  current_values_.clear();
  return t;
}

Tape Compiler::take_per_run() {
  Tape t;
  t.code = per_run_;
  t.seal();
  return t;
}

Variability Compiler::variability_of(uint32_t a, uint32_t b, uint32_t c, int arity) {
  Variability v = slots_.variability(a);
  if (arity >= 2) v = std::max(v, slots_.variability(b));
  if (arity >= 3) v = std::max(v, slots_.variability(c));
  return v;
}

uint32_t Compiler::emit(Op op, uint32_t a, uint32_t b, uint32_t c) {
  const int arity = op_operands(op);
  if (arity < 2) b = 0;
  if (arity < 3) c = 0;
  if (op == Op::Select && slots_.variability(a) == Variability::Const)
    return slots_.initial(a) != 0 ? b : c;
  // Exact identities (x*1, x+0, ...) and x*0 = 0: symbolic dynamics is full
  // of zero entries (M12 = 0), and a product with a zero constant stays zero
  // whatever the other factor.
  auto is = [&](uint32_t slot, double v) {
    return slots_.variability(slot) == Variability::Const && slots_.initial(slot) == v;
  };
  switch (op) {
    case Op::Mul:
      if (is(a, 0) || is(b, 0)) return slots_.constant(0.0);
      if (is(a, 1)) return b;
      if (is(b, 1)) return a;
      break;
    case Op::Add:
      if (is(a, 0)) return b;
      if (is(b, 0)) return a;
      break;
    case Op::Sub:
      if (is(b, 0)) return a;
      if (is(a, 0)) return emit(Op::Neg, b);
      break;
    case Op::Div:
      if (is(b, 1)) return a;
      // 0/x = 0 on the same terms as x*0 = 0: the cofactors of a matrix with
      // zero entries (MQValue's MM12 = (M32*M13 - M12*M33)/DETM) vanish.
      if (is(a, 0)) return slots_.constant(0.0);
      break;
    default: break;
  }
  const Variability v = variability_of(a, b, c, arity);
  if (v == Variability::Const) {
    const double x = slots_.initial(a);
    const double y = arity >= 2 ? slots_.initial(b) : 0.0;
    const double z = arity >= 3 ? slots_.initial(c) : 0.0;
    return slots_.constant(apply(op, x, y, z));
  }
  const bool per_run = initial_phase_ || v == Variability::Run;
  Op final_op = op;
  if (!per_run && lock_modes_) {
    const Op locked = locked_variant(op);
    if (locked != Op::Count) final_op = locked;
  }
  auto& values = per_run ? per_run_values_ : current_values_;
  auto& code = per_run ? per_run_ : current_;
  const Key key{final_op, a, b, c};
  if (auto it = values.find(key); it != values.end()) return it->second;

  const uint32_t dst = slots_.add(0.0, per_run ? Variability::Run : Variability::Dynamic);
  temporary_.resize(slots_.size(), 0);
  temporary_[dst] = 1;
  uint32_t c_field = c;
  if (is_locked(final_op)) {
    Mode m{final_op, a, b, n_roots_, op_info(final_op).roots, statement_,
           origin_offset_, origin_end_, when_};
    n_roots_ += m.n_roots;
    c_field = static_cast<uint32_t>(modes_.size());
    modes_.push_back(m);
  }
  code.push_back({final_op, dst, a, b, c_field});
  values.emplace(key, dst);
  (per_run ? last_per_run_key_ : last_current_key_) = key;
  return dst;
}


uint32_t Compiler::value(const ast::Expr& e) {
  return std::visit(
      [&](const auto& n) -> uint32_t {
        using T = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<T, ast::Number>) {
          return slots_.constant(n.value);
        } else if constexpr (std::is_same_v<T, ast::Ref>) {
          if (!n.system)
            if (auto c = builtin_constant(n.name.key)) return slots_.constant(*c);
          return (*resolve_)(n);
        } else if constexpr (std::is_same_v<T, ast::Unary>) {
          const uint32_t x = value(*n.operand);
          // +x is x itself, not a copy.
          return n.op == ast::UnaryOp::Plus ? x : emit(unary_op(n.op), x);
        } else if constexpr (std::is_same_v<T, ast::Binary>) {
          if (n.op == ast::BinaryOp::Mul || n.op == ast::BinaryOp::Add || n.op == ast::BinaryOp::Sub)
            return chain(e);
          const uint32_t l = value(*n.lhs);
          const uint32_t r = value(*n.rhs);
          const Op op = binary_op(n.op);
          // x^2 is exactly x*x; other powers keep pow()'s rounding.
          if (op == Op::Pow && slots_.variability(r) == Variability::Const &&
              slots_.initial(r) == 2.0)
            return emit(Op::Square, l);
          set_origin(e);
          return emit(op, l, r);
        } else if constexpr (std::is_same_v<T, ast::Call>) {
          const Builtin* f = find_builtin(n.function.key);
          assert(f && "the checker rejects unknown functions");
          std::vector<uint32_t> args;
          for (const auto& a : n.args) args.push_back(value(*a));
          set_origin(e);
          if (f->max_args == 1) return emit(f->op, args[0]);
          if (f->op == Op::Mod && lock_modes_ &&
              slots_.variability(args[1]) == Variability::Const && slots_.initial(args[1]) != 0 &&
              variability_of(args[0], args[1], 0, 2) == Variability::Dynamic) {
            // mod(a, b) = a - b floor(a/b): written out so that the floor is
            // a locked mode whose jumps the solver locates.
            const uint32_t q = emit(Op::Div, args[0], args[1]);
            const uint32_t fl = emit(Op::Floor, q);
            return emit(Op::Sub, args[0], emit(Op::Mul, args[1], fl));
          }
          uint32_t acc = emit(f->op, args[0], args[1]);
          for (size_t i = 2; i < args.size(); ++i) acc = emit(f->op, acc, args[i]);
          return acc;
        } else {  // ast::Conditional
          const uint32_t c = value(*n.condition);
          const uint32_t t = value(*n.then_value);
          const uint32_t f = value(*n.else_value);
          if (t == f) return t;
          return emit(Op::Select, c, t, f);
        }
      },
      e.node);
}

namespace {

// The operands of a chain of products (a*b*c) or of sums and differences
// (a - b + c), with the sign of each term.
void flatten(const ast::Expr& e, bool product, bool negative,
             std::vector<std::pair<const ast::Expr*, bool>>& out) {
  if (const auto* b = std::get_if<ast::Binary>(&e.node)) {
    if (product && b->op == ast::BinaryOp::Mul) {
      flatten(*b->lhs, true, false, out);
      flatten(*b->rhs, true, false, out);
      return;
    }
    if (!product && (b->op == ast::BinaryOp::Add || b->op == ast::BinaryOp::Sub)) {
      flatten(*b->lhs, false, negative, out);
      flatten(*b->rhs, false, b->op == ast::BinaryOp::Sub ? !negative : negative, out);
      return;
    }
  }
  out.emplace_back(&e, negative);
}

}  // namespace

// A product or sum whose operands are partly run-time constants is
// regrouped so that the constants combine once per run (4*cos(q)*m3*l2*l3
// becomes cos(q) * (4*m3*l2*l3)); this changes only rounding.
uint32_t Compiler::chain(const ast::Expr& e) {
  const auto& bin = std::get<ast::Binary>(e.node);
  const bool product = bin.op == ast::BinaryOp::Mul;
  std::vector<std::pair<const ast::Expr*, bool>> items;
  flatten(e, product, false, items);
  std::vector<std::pair<uint32_t, bool>> constant, dynamic, all;
  for (const auto& [expr, negative] : items) {
    const uint32_t v = value(*expr);
    all.emplace_back(v, negative);
    (slots_.variability(v) == Variability::Dynamic ? dynamic : constant).emplace_back(v, negative);
  }
  const Op join = product ? Op::Mul : Op::Add;
  // Folds a list left to right as the source would.
  auto fold = [&](const std::vector<std::pair<uint32_t, bool>>& list) {
    uint32_t acc = list[0].first;
    if (list[0].second) acc = emit(Op::Neg, acc);
    for (size_t i = 1; i < list.size(); ++i)
      acc = emit(list[i].second ? Op::Sub : join, acc, list[i].first);
    return acc;
  };
  if (constant.size() < 2 || dynamic.empty()) return fold(all);
  const uint32_t d = fold(dynamic);
  const uint32_t k = fold(constant);
  return emit(join, d, k);
}

// Where a tape takes both the sine and the cosine of one value, a single
// sincos call computes them.
void fuse_sin_cos(std::vector<Instr>& code) {
  std::map<uint32_t, size_t> sin_at, cos_at;
  for (size_t i = 0; i < code.size(); ++i) {
    if (code[i].op == Op::Sin) sin_at.emplace(code[i].a, i);
    if (code[i].op == Op::Cos) cos_at.emplace(code[i].a, i);
  }
  std::vector<char> removed(code.size(), 0);
  for (const auto& [operand, si] : sin_at) {
    auto it = cos_at.find(operand);
    if (it == cos_at.end()) continue;
    const size_t ci = it->second;
    const size_t first = std::min(si, ci);
    const Instr fused{Op::SinCos, code[si].dst, operand, 0, code[ci].dst};
    removed[std::max(si, ci)] = 1;
    code[first] = fused;
  }
  size_t k = 0;
  for (size_t i = 0; i < code.size(); ++i)
    if (!removed[i]) code[k++] = code[i];
  code.resize(k);
}

namespace {

// An operation whose result is a temporary read only by the next operation
// that reads it (its consumer) joins that consumer as one instruction of
// three operands: fewer dispatches and no store and load of the temporary,
// with the same two roundings in the same order. `second`: the temporary is
// the consumer's second operand (only where the consumer commutes exactly,
// as IEEE addition and multiplication do, or where the fused row says so).
struct Fusion {
  Op producer, consumer;
  bool second;
  Op fused;  // fused(x, y, z) with x, y the producer's operands, z the other
};
constexpr Fusion kFusions[] = {
    {Op::Mul, Op::Add, false, Op::MulAdd},  // x*y + z
    {Op::Mul, Op::Add, true, Op::MulAdd},   // z + x*y
    {Op::Mul, Op::Sub, false, Op::MulSub},  // x*y - z
    {Op::Mul, Op::Sub, true, Op::SubMul},   // z - x*y
    {Op::Mul, Op::Mul, false, Op::MulMul},  // (x*y)*z
    {Op::Mul, Op::Mul, true, Op::MulMul},   // z*(x*y)
    {Op::Mul, Op::Div, false, Op::MulDiv},  // (x*y)/z
    {Op::Add, Op::Add, false, Op::AddAdd},  // (x+y)+z
    {Op::Add, Op::Add, true, Op::AddAdd},   // z+(x+y)
    {Op::Add, Op::Div, false, Op::AddDiv},  // (x+y)/z
    {Op::Sub, Op::Mul, false, Op::SubMulBy},  // (x-y)*z
    {Op::Sub, Op::Mul, true, Op::SubMulBy},   // z*(x-y)
    // A producer of one operand: fused(x, z). Negation is exact.
    {Op::Neg, Op::Div, false, Op::NegDiv},  // (-x)/z
    {Op::Mul, Op::NegDiv, false, Op::MulNegDiv},  // (-(x*y))/z
};

}  // namespace

void fuse_pairs(std::vector<Instr>& code, const std::vector<char>& temporary,
                const std::vector<Mode>& modes) {
  std::vector<int> uses(temporary.size(), 0);
  auto operands = [](const Instr& in, auto&& f) {
    f(in.a);
    if (op_operands(in.op) >= 2) f(in.b);
    if (op_operands(in.op) >= 3) f(in.c);
  };
  for (const Instr& in : code)
    operands(in, [&](uint32_t s) { if (s < uses.size()) ++uses[s]; });
  for (const Mode& m : modes) {  // root functions read mode operands
    if (m.a < uses.size()) uses[m.a] += 2;
    if (m.b < uses.size()) uses[m.b] += 2;
  }
  std::vector<int> defined_at(temporary.size(), -1);
  std::vector<char> removed(code.size(), 0);
  for (size_t i = 0; i < code.size(); ++i) {
    Instr& in = code[i];
    // The instruction defining temporary `s` if only this one reads it.
    auto single_use = [&](uint32_t s) -> int {
      if (s >= temporary.size() || !temporary[s] || uses[s] != 1 || defined_at[s] < 0) return -1;
      return defined_at[s];
    };
    // Again while the fused instruction has two operands: it may take its
    // own producer (a*b, -, / becomes mulnegdiv).
    for (bool fused = true; fused && op_operands(in.op) == 2;) {
      fused = false;
      for (const Fusion& f : kFusions) {
        if (f.consumer != in.op) continue;
        const int p = single_use(f.second ? in.b : in.a);
        if (p < 0 || code[p].op != f.producer) continue;
        const uint32_t other = f.second ? in.a : in.b;
        if (op_operands(f.producer) == 1)
          in = Instr{f.fused, in.dst, code[p].a, other, 0};
        else
          in = Instr{f.fused, in.dst, code[p].a, code[p].b, other};
        removed[p] = 1;
        fused = true;
        break;
      }
    }
    if (in.dst < defined_at.size()) defined_at[in.dst] = static_cast<int>(i);
    if (in.op == Op::SinCos && in.c < defined_at.size()) defined_at[in.c] = static_cast<int>(i);
  }
  size_t k = 0;
  for (size_t i = 0; i < code.size(); ++i)
    if (!removed[i]) code[k++] = code[i];
  code.resize(k);
}

void Compiler::call(uint32_t index, const std::vector<uint32_t>& writes) {
  (initial_phase_ ? per_run_ : current_).push_back({Op::Call, 0, 0, 0, index});
  for (uint32_t w : writes) slots_.variability(w) = Variability::Dynamic;
}

void Compiler::assign(uint32_t target, const ast::Expr& expr, const Resolve& resolve,
                      uint32_t statement, int when) {
  resolve_ = &resolve;
  statement_ = statement;
  when_ = when;
  per_run_start_ = per_run_.size();
  current_start_ = current_.size();
  const uint32_t r = value(expr);
  resolve_ = nullptr;
  if (r == target) return;  // compiled before (the per-run part is shared)

  const Variability v = slots_.variability(r);
  if (v == Variability::Const) {
    // A constant assignment needs no code: the slot starts with its value.
    slots_.initial(target) = slots_.initial(r);
    slots_.variability(target) = Variability::Const;
    return;
  }
  const bool per_run = initial_phase_ || v == Variability::Run;
  auto& code = per_run ? per_run_ : current_;
  auto& values = per_run ? per_run_values_ : current_values_;
  const size_t start = per_run ? per_run_start_ : current_start_;
  slots_.variability(target) = per_run ? Variability::Run : Variability::Dynamic;

  // When the value was computed by this very assignment, write it straight
  // into the target instead of into a temporary and copying.
  if (code.size() > start && code.back().dst == r) {
    values[per_run ? last_per_run_key_ : last_current_key_] = target;
    code.back().dst = target;
    return;
  }
  // Also when the instruction that computed it into a temporary is not the
  // last (the sum m*x + 0*y ends at the product, with the unused y after
  // it), or belongs to an earlier assignment (whose value it was not): that
  // instruction writes the target and the later ones read it there, unless
  // the tape reads or writes the target anywhere else. Not in the per-run
  // tape, whose temporaries the other tapes read.
  if (!per_run && r < temporary_.size() && temporary_[r]) {
    size_t j = code.size();
    while (j > 0 && code[j - 1].dst != r) --j;
    auto touches = [](const Instr& in, uint32_t slot) {
      const int n = in.op == Op::Call ? 0 : op_operands(in.op);
      return in.op == Op::Call || in.dst == slot || (in.op == Op::SinCos && in.c == slot) ||
             (n >= 1 && in.a == slot) || (n >= 2 && in.b == slot) ||
             (n >= 3 && !is_locked(in.op) && in.c == slot);
    };
    bool target_touched = false;
    for (const Instr& in : code) target_touched = target_touched || touches(in, target);
    if (j > 0 && code[j - 1].op != Op::SinCos && !target_touched) {
      code[j - 1].dst = target;
      for (size_t k = j; k < code.size(); ++k) {
        Instr& in = code[k];
        const int n = op_operands(in.op);
        if (n >= 1 && in.a == r) in.a = target;
        if (n >= 2 && in.b == r) in.b = target;
        if (n >= 3 && in.c == r) in.c = target;
      }
      for (Mode& m : modes_) {  // root functions made by this assignment may read it
        if (m.a == r) m.a = target;
        if (m.b == r) m.b = target;
      }
      for (auto& [key, slot] : values)
        if (slot == r) slot = target;
      return;
    }
  }
  code.push_back({Op::Copy, target, r, 0, 0});
}

}  // namespace clyde::interp
