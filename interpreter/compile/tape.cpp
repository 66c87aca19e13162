#include "interpreter/compile/tape.hpp"

#include "interpreter/system/block.hpp"

#include <cmath>
#include <sstream>

namespace clyde::interp {
namespace {

template <bool Update>
inline void execute(const Tape& tape, double* s, const double* modes_in, double* modes_out,
                    const double* forced) {
  for (const Instr& in : tape.code) {
    const double a = s[in.a];
    switch (in.op) {
      case Op::Call: {
        const BlockCall& call = (*tape.calls)[in.c];
        BlockValues values(s, call.slots);
        call.block->evaluate(call.unit, values);
        break;
      }
      case Op::Copy: s[in.dst] = a; break;
      case Op::Add: s[in.dst] = a + s[in.b]; break;
      case Op::Sub: s[in.dst] = a - s[in.b]; break;
      case Op::Mul: s[in.dst] = a * s[in.b]; break;
      case Op::Div: s[in.dst] = a / s[in.b]; break;
      case Op::Neg: s[in.dst] = -a; break;
      case Op::Pow: s[in.dst] = std::pow(a, s[in.b]); break;
      case Op::Square: s[in.dst] = a * a; break;
      case Op::Cube: s[in.dst] = a * a * a; break;
      case Op::Sin: s[in.dst] = std::sin(a); break;
      case Op::Cos: s[in.dst] = std::cos(a); break;
      case Op::Tan: s[in.dst] = std::tan(a); break;
      case Op::Asin: s[in.dst] = std::asin(a); break;
      case Op::Acos: s[in.dst] = std::acos(a); break;
      case Op::Atan: s[in.dst] = std::atan(a); break;
      case Op::Sinh: s[in.dst] = std::sinh(a); break;
      case Op::Cosh: s[in.dst] = std::cosh(a); break;
      case Op::Tanh: s[in.dst] = std::tanh(a); break;
      case Op::Exp: s[in.dst] = std::exp(a); break;
      case Op::Log: s[in.dst] = std::log(a); break;
      case Op::Log10: s[in.dst] = std::log10(a); break;
      case Op::Sqrt: s[in.dst] = std::sqrt(a); break;
      case Op::Abs: s[in.dst] = std::fabs(a); break;
      case Op::Sign: s[in.dst] = sign_of(a); break;
      case Op::Floor: s[in.dst] = std::floor(a); break;
      case Op::Atan2: s[in.dst] = std::atan2(a, s[in.b]); break;
      case Op::Min: s[in.dst] = std::fmin(a, s[in.b]); break;
      case Op::Max: s[in.dst] = std::fmax(a, s[in.b]); break;
      case Op::Mod: s[in.dst] = mod_of(a, s[in.b]); break;
      case Op::Lt: s[in.dst] = truth(a < s[in.b]); break;
      case Op::Le: s[in.dst] = truth(a <= s[in.b]); break;
      case Op::Gt: s[in.dst] = truth(a > s[in.b]); break;
      case Op::Ge: s[in.dst] = truth(a >= s[in.b]); break;
      case Op::Eq: s[in.dst] = truth(a == s[in.b]); break;
      case Op::Ne: s[in.dst] = truth(a != s[in.b]); break;
      case Op::And: s[in.dst] = truth(a != 0 && s[in.b] != 0); break;
      case Op::Or: s[in.dst] = truth(a != 0 || s[in.b] != 0); break;
      case Op::Not: s[in.dst] = truth(a == 0); break;
      case Op::Select: s[in.dst] = a != 0 ? s[in.b] : s[in.c]; break;
      case Op::SinCos: ::sincos(a, &s[in.dst], &s[in.c]); break;
      case Op::MulAdd: s[in.dst] = a * s[in.b] + s[in.c]; break;
      case Op::MulSub: s[in.dst] = a * s[in.b] - s[in.c]; break;
      case Op::SubMul: s[in.dst] = s[in.c] - a * s[in.b]; break;
      default: {
        // Locked operations: the mode holds the branch.
        double m;
        if constexpr (Update) {
          const double f = forced ? forced[in.c] : std::nan("");
          switch (in.op) {
            case Op::AbsM: m = a >= 0; break;
            case Op::SignM: m = sign_of(a); break;
            case Op::MinM: m = a <= s[in.b]; break;
            case Op::MaxM: m = a >= s[in.b]; break;
            case Op::FloorM: m = std::floor(a); break;
            default: m = apply(in.op, a, s[in.b]); break;
          }
          if (!std::isnan(f)) m = f;
          modes_out[in.c] = m;
        } else {
          m = modes_in[in.c];
        }
        switch (in.op) {
          case Op::AbsM: s[in.dst] = m != 0 ? a : -a; break;
          // A sign locked at 0 (its operand started exactly at zero) follows
          // the operand until the first crossing locks it.
          case Op::SignM: s[in.dst] = m != 0 ? m : sign_of(a); break;
          case Op::MinM:
          case Op::MaxM: s[in.dst] = m != 0 ? a : s[in.b]; break;
          default: s[in.dst] = m; break;  // relations and floor
        }
      }
    }
  }
}

}  // namespace

void run(const Tape& tape, double* slots, const double* modes) {
  execute<false>(tape, slots, modes, nullptr, nullptr);
}

void run_updating(const Tape& tape, double* slots, double* modes, const double* forced) {
  execute<true>(tape, slots, modes, modes, forced);
}

void mode_roots(const std::vector<Mode>& modes, const double* s, const double* mv, double* g) {
  for (size_t i = 0; i < modes.size(); ++i) {
    const Mode& m = modes[i];
    double* out = g + m.first_root;
    switch (m.op) {
      case Op::AbsM:
      case Op::SignM: out[0] = s[m.a]; break;
      case Op::FloorM:
        out[0] = s[m.a] - mv[i];
        out[1] = s[m.a] - (mv[i] + 1);
        break;
      default: out[0] = s[m.a] - s[m.b]; break;
    }
  }
}

double mode_after_crossing(const Mode& mode, double current, int which, int direction) {
  const bool rising = direction > 0;
  switch (mode.op) {
    case Op::LtM:
    case Op::LeM: return rising ? 0 : 1;
    case Op::GtM:
    case Op::GeM: return rising ? 1 : 0;
    case Op::EqM: return 0;
    case Op::NeM: return 1;
    case Op::AbsM: return rising ? 1 : 0;
    case Op::SignM: return rising ? 1 : -1;
    case Op::MinM: return rising ? 0 : 1;  // a rose above b: b is the minimum
    case Op::MaxM: return rising ? 1 : 0;
    case Op::FloorM:
      if (which == 0) return rising ? current : current - 1;
      return rising ? current + 1 : current;
    default: return current;
  }
}

std::string disassemble(const Tape& tape) {
  std::ostringstream out;
  for (const Instr& in : tape.code) {
    out << "s" << in.dst << " = " << op_name(in.op) << " s" << in.a;
    switch (in.op) {
      case Op::Copy: case Op::Neg: case Op::Square: case Op::Cube: case Op::Sin: case Op::Cos:
      case Op::Tan: case Op::Asin: case Op::Acos: case Op::Atan: case Op::Sinh: case Op::Cosh:
      case Op::Tanh: case Op::Exp: case Op::Log: case Op::Log10: case Op::Sqrt: case Op::Abs:
      case Op::Sign: case Op::Floor: case Op::Not:
        break;
      case Op::Select: out << " s" << in.b << " s" << in.c; break;
      case Op::SinCos: out << " (cos to s" << in.c << ")"; break;
      case Op::MulAdd: case Op::MulSub: case Op::SubMul: out << " s" << in.b << " s" << in.c; break;
      case Op::Call: out << " (block call " << in.c << ")"; break;
      case Op::AbsM: case Op::SignM: case Op::FloorM: out << " m" << in.c; break;
      default:
        out << " s" << in.b;
        if (is_locked(in.op)) out << " m" << in.c;
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace clyde::interp
