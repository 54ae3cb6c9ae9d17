#include "plus_curvature.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <typeinfo>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/line_manifold.h"
#include "ceres/sphere_manifold.h"
#include "lie_group_math.h"
#include "proxnlp/se2_manifold.h"
#include "proxnlp/se3_manifold.h"
#include "proxnlp/so3_manifold.h"

#if __has_include(<cxxabi.h>)
#include <cxxabi.h>
#define PROXNLP_HAVE_CXXABI 1
#endif

// The closed forms, each from its class's Plus (δ → 0, second order):
//
// - QuaternionManifold, EigenQuaternionManifold: Plus(x, δ) = Exp(δ) x,
//   Exp(δ) = (cos|δ|, sin|δ| δ/|δ|) = (1 − |δ|²/2, δ) + O(|δ|³). The
//   quaternion product is bilinear, so ∂²Plus/∂δ_i∂δ_j = −δ_ij x.
// - SO3Manifold: q ⊗ Exp(δ), Exp(δ) = (sin(|δ|/2) δ/|δ|, cos(|δ|/2)), whose
//   scalar part is 1 − |δ|²/8: ∂²Plus = −¼ δ_ij q.
// - SphereManifold: Plus(x, δ) = |x| H (sin(|δ|/2) δ/|δ|, cos(|δ|/2)) with H
//   the Householder reflection that maps e_n to x/|x|: ∂²Plus = −¼ δ_ij x.
// - LineManifold: the direction moves as on SphereManifold (−¼ δ_ij d); the
//   origin moves by H (δ_o/2, 0), linear in δ_o and independent of δ_d.
// - SE2Manifold: Plus = (t + R(θ) V(φ) ρ, θ + φ) with
//   V(φ) = [[sin φ/φ, −(1 − cos φ)/φ], [(1 − cos φ)/φ, sin φ/φ]]
//   = I + (φ/2) [[0, −1], [1, 0]] + O(φ²): only ∂²/∂ρ∂φ survives,
//   R(θ) (0, ½) for ρ_x and R(θ) (−½, 0) for ρ_y. (The wrap of θ + φ is
//   locally constant.)
// - SE3Manifold: Plus = (t + R(q) V(ω) ρ, q ⊗ Exp(ω)), V(ω) = I + ½[ω]× +
//   O(|ω|²): ∂²t/∂ρ_i∂ω_j = ½ R(q) (e_j × e_i), so with h = R(q)ᵀ g_t the
//   (ρ, ω) block of C is ½[h]×; the rotation is as SO3Manifold.
// - EuclideanManifold, SubsetManifold: Plus is affine in δ, C = 0.
//
// Identification. The classes that are not templates (and the DYNAMIC
// instances of the templates) are found by dynamic_cast. The templates
// EuclideanManifold<N>, SphereManifold<N>, LineManifold<N> and
// ProductManifold<M...> cannot be: there is no way to dynamic_cast to "any
// N" or "any M...", and ProductManifold keeps its parts private. For those
// the manifold's dynamic type is read from its RTTI name (demangled on
// GCC/Clang), e.g. "ceres::ProductManifold<ceres::EigenQuaternionManifold,
// ceres::EuclideanManifold<3>>", which gives the parts in order; their
// sizes follow from the template arguments, and at most one part of
// unknown size (DYNAMIC, SubsetManifold) takes what the product's own
// sizes leave. A part that is not one of the classes above (a user type,
// or one held as a plain ceres::Manifold*) makes the whole manifold fall
// back to second differences.

namespace proxnlp::internal {
namespace {

using Piece = PlusCurvature::Piece;
using Kind = Piece::Kind;
using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// What a manifold's type says about its Plus.
struct Model {
  enum class Type {
    kFlat,
    kQuaternion,  // Ceres's two quaternion manifolds
    kSphere,
    kLine,
    kSE2,
    kSO3,
    kSE3,
    kProduct,
    kUnknown,
  };
  Type type = Type::kUnknown;
  int ambient_size = -1;  // −1: not given by the type
  int tangent_size = -1;
  std::vector<Model> parts;  // kProduct
};

Model Sized(Model::Type type, int ambient_size, int tangent_size) {
  Model model;
  model.type = type;
  model.ambient_size = ambient_size;
  model.tangent_size = tangent_size;
  return model;
}

// A template family with size parameter n (ceres::DYNAMIC = −1: unknown).
Model Family(Model::Type type, int n) {
  if (n < 0) return Sized(type, -1, -1);
  switch (type) {
    case Model::Type::kSphere:
      return Sized(type, n, n - 1);
    case Model::Type::kLine:
      return Sized(type, 2 * n, 2 * n - 2);
    default:
      return Sized(type, n, n);
  }
}

Model Product(std::vector<Model> parts) {
  Model model;
  model.type = Model::Type::kProduct;
  model.ambient_size = 0;
  model.tangent_size = 0;
  for (const Model& part : parts) {
    if (part.ambient_size < 0 || part.tangent_size < 0) {
      model.ambient_size = model.tangent_size = -1;
      break;
    }
    model.ambient_size += part.ambient_size;
    model.tangent_size += part.tangent_size;
  }
  model.parts = std::move(parts);
  return model;
}

// --- Type names --------------------------------------------------------------

// A parsed type name: "ceres::SphereManifold<3>" is {"ceres::SphereManifold",
// {{"3"}}}. Pointers, references and cv-qualifiers are dropped (every class
// recognised below is final, so a pointer to one is one).
struct TypeName {
  std::string name;
  std::vector<TypeName> arguments;
};

class TypeNameParser {
 public:
  explicit TypeNameParser(const std::string& text) : text_(text) {}

  bool Parse(TypeName* type) { return ParseType(type) && pos_ == text_.size(); }

 private:
  static bool IsNameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
           c == ':' || c == '-';
  }
  static bool IsKeyword(const std::string& word) {
    return word == "const" || word == "volatile" || word == "class" ||
           word == "struct" || word == "__ptr64";
  }
  void SkipSpaces() {
    while (pos_ < text_.size() && text_[pos_] == ' ') ++pos_;
  }
  std::string ReadWord() {
    const size_t begin = pos_;
    while (pos_ < text_.size() && IsNameChar(text_[pos_])) ++pos_;
    return text_.substr(begin, pos_ - begin);
  }
  // Keywords, '*' and '&' after a type.
  void SkipSuffixes() {
    for (;;) {
      SkipSpaces();
      if (pos_ < text_.size() && (text_[pos_] == '*' || text_[pos_] == '&')) {
        ++pos_;
        continue;
      }
      const size_t before = pos_;
      if (IsKeyword(ReadWord())) continue;
      pos_ = before;
      return;
    }
  }
  bool ParseType(TypeName* type) {
    SkipSpaces();
    std::string word = ReadWord();
    while (IsKeyword(word)) {
      SkipSpaces();
      word = ReadWord();
    }
    if (word.empty()) return false;
    type->name = word;
    SkipSpaces();
    if (pos_ < text_.size() && text_[pos_] == '<') {
      ++pos_;
      for (;;) {
        type->arguments.emplace_back();
        if (!ParseType(&type->arguments.back())) return false;
        SkipSpaces();
        if (pos_ >= text_.size()) return false;
        const char c = text_[pos_++];
        if (c == '>') break;
        if (c != ',') return false;
      }
    }
    SkipSuffixes();
    return true;
  }

  const std::string& text_;
  size_t pos_ = 0;
};

std::string Demangle(const char* name) {
#ifdef PROXNLP_HAVE_CXXABI
  int status = 0;
  char* demangled = abi::__cxa_demangle(name, nullptr, nullptr, &status);
  if (status == 0 && demangled != nullptr) {
    std::string result(demangled);
    std::free(demangled);
    return result;
  }
  std::free(demangled);
#endif
  return name;  // MSVC's names are readable as they are.
}

// "std::__1::unique_ptr" (libc++), "std::__cxx11::..." → "std::unique_ptr".
std::string WithoutInlineNamespaces(std::string name) {
  for (const char* inline_namespace : {"__1::", "__cxx11::"}) {
    for (size_t at; (at = name.find(inline_namespace)) != std::string::npos;) {
      name.erase(at, std::char_traits<char>::length(inline_namespace));
    }
  }
  return name;
}

// The integer template argument of a family, or −2 when it is not one.
int SizeArgument(const TypeName& type) {
  if (type.arguments.size() != 1) return -2;
  const std::string& text = type.arguments[0].name;
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < -1 || value > 1 << 20) return -2;
  return static_cast<int>(value);
}

Model FromTypeName(const TypeName& type) {
  const std::string name = WithoutInlineNamespaces(type.name);
  if ((name == "std::unique_ptr" || name == "std::shared_ptr") &&
      !type.arguments.empty()) {
    return FromTypeName(type.arguments[0]);
  }
  struct FamilyName {
    const char* name;
    Model::Type type;
  };
  for (const FamilyName& family :
       {FamilyName{"ceres::EuclideanManifold", Model::Type::kFlat},
        FamilyName{"ceres::SphereManifold", Model::Type::kSphere},
        FamilyName{"ceres::LineManifold", Model::Type::kLine}}) {
    if (name == family.name) {
      const int n = SizeArgument(type);
      return n < -1 ? Model() : Family(family.type, n);
    }
  }
  if (name == "ceres::SubsetManifold") return Sized(Model::Type::kFlat, -1, -1);
  if (name == "ceres::QuaternionManifold" ||
      name == "ceres::EigenQuaternionManifold") {
    return Sized(Model::Type::kQuaternion, 4, 3);
  }
  if (name == "proxnlp::SO3Manifold") return Sized(Model::Type::kSO3, 4, 3);
  if (name == "proxnlp::SE2Manifold") return Sized(Model::Type::kSE2, 3, 3);
  if (name == "proxnlp::SE3Manifold") return Sized(Model::Type::kSE3, 7, 6);
  if (name == "ceres::ProductManifold" && type.arguments.size() >= 2) {
    std::vector<Model> parts;
    for (const TypeName& argument : type.arguments) {
      parts.push_back(FromTypeName(argument));
    }
    return Product(std::move(parts));
  }
  return Model();
}

Model Identify(const ceres::Manifold& manifold) {
  const ceres::Manifold* m = &manifold;
  if (dynamic_cast<const ceres::SubsetManifold*>(m) != nullptr ||
      dynamic_cast<const ceres::EuclideanManifold<ceres::DYNAMIC>*>(m) !=
          nullptr) {
    return Sized(Model::Type::kFlat, -1, -1);
  }
  if (dynamic_cast<const ceres::QuaternionManifold*>(m) != nullptr ||
      dynamic_cast<const ceres::EigenQuaternionManifold*>(m) != nullptr) {
    return Sized(Model::Type::kQuaternion, 4, 3);
  }
  if (dynamic_cast<const SO3Manifold*>(m) != nullptr) {
    return Sized(Model::Type::kSO3, 4, 3);
  }
  if (dynamic_cast<const SE2Manifold*>(m) != nullptr) {
    return Sized(Model::Type::kSE2, 3, 3);
  }
  if (dynamic_cast<const SE3Manifold*>(m) != nullptr) {
    return Sized(Model::Type::kSE3, 7, 6);
  }
  if (dynamic_cast<const ceres::SphereManifold<ceres::DYNAMIC>*>(m) !=
      nullptr) {
    return Sized(Model::Type::kSphere, -1, -1);
  }
  if (dynamic_cast<const ceres::LineManifold<ceres::DYNAMIC>*>(m) != nullptr) {
    return Sized(Model::Type::kLine, -1, -1);
  }
  const std::string text = Demangle(typeid(manifold).name());
  TypeName type;
  if (!TypeNameParser(text).Parse(&type)) return Model();
  return FromTypeName(type);
}

// --- Pieces ------------------------------------------------------------------

Piece MakePiece(Kind kind, int ambient_offset, int ambient_size,
                int tangent_offset, int tangent_size,
                double speed_squared = 0.0) {
  return {kind,           ambient_offset, ambient_size,
          tangent_offset, tangent_size,   speed_squared};
}

// Appends the pieces of `model` with actual sizes (ambient, tangent) at the
// given offsets. False when the sizes do not fit the model or a part is
// unknown.
bool AppendPieces(const Model& model, int ambient, int tangent,
                  int ambient_offset, int tangent_offset,
                  std::vector<Piece>* pieces) {
  if ((model.ambient_size >= 0 && model.ambient_size != ambient) ||
      (model.tangent_size >= 0 && model.tangent_size != tangent) ||
      tangent < 0 || tangent > ambient) {
    return false;
  }
  switch (model.type) {
    case Model::Type::kFlat:
      return true;
    case Model::Type::kQuaternion:
      pieces->push_back(MakePiece(Kind::kGreatCircle, ambient_offset, 4,
                                  tangent_offset, 3, 1.0));
      return true;
    case Model::Type::kSO3:
      pieces->push_back(MakePiece(Kind::kGreatCircle, ambient_offset, 4,
                                  tangent_offset, 3, 0.25));
      return true;
    case Model::Type::kSphere:
      if (ambient < 2 || tangent != ambient - 1) return false;
      pieces->push_back(MakePiece(Kind::kGreatCircle, ambient_offset, ambient,
                                  tangent_offset, tangent, 0.25));
      return true;
    case Model::Type::kLine: {
      const int n = ambient / 2;
      if (ambient % 2 != 0 || n < 2 || tangent != 2 * n - 2) return false;
      pieces->push_back(MakePiece(Kind::kGreatCircle, ambient_offset + n, n,
                                  tangent_offset + n - 1, n - 1, 0.25));
      return true;
    }
    case Model::Type::kSE2:
      pieces->push_back(MakePiece(Kind::kSE2Translation, ambient_offset, 3,
                                  tangent_offset, 3));
      return true;
    case Model::Type::kSE3:
      pieces->push_back(MakePiece(Kind::kSE3Translation, ambient_offset, 7,
                                  tangent_offset, 6));
      pieces->push_back(MakePiece(Kind::kGreatCircle, ambient_offset + 3, 4,
                                  tangent_offset + 3, 3, 0.25));
      return true;
    case Model::Type::kProduct: {
      // The part of unknown size (at most one) takes what the others leave.
      int unknown = -1;
      int known_ambient = 0, known_tangent = 0;
      for (size_t k = 0; k < model.parts.size(); ++k) {
        const Model& part = model.parts[k];
        if (part.ambient_size < 0 || part.tangent_size < 0) {
          if (unknown >= 0) return false;
          unknown = static_cast<int>(k);
        } else {
          known_ambient += part.ambient_size;
          known_tangent += part.tangent_size;
        }
      }
      if (unknown < 0 &&
          (known_ambient != ambient || known_tangent != tangent)) {
        return false;
      }
      for (size_t k = 0; k < model.parts.size(); ++k) {
        const Model& part = model.parts[k];
        const bool is_unknown = static_cast<int>(k) == unknown;
        const int a = is_unknown ? ambient - known_ambient : part.ambient_size;
        const int t = is_unknown ? tangent - known_tangent : part.tangent_size;
        if (!AppendPieces(part, a, t, ambient_offset, tangent_offset, pieces)) {
          return false;
        }
        ambient_offset += a;
        tangent_offset += t;
      }
      return true;
    }
    case Model::Type::kUnknown:
      return false;
  }
  return false;
}

// g·(Plus(x, δ) − x), false when Plus fails or is not finite.
bool PlusAlong(const ceres::Manifold& manifold, const double* x,
               const double* g, const Eigen::VectorXd& delta,
               Eigen::VectorXd* plus, double* value) {
  if (!manifold.Plus(x, delta.data(), plus->data())) return false;
  double sum = 0.0;
  for (int a = 0; a < plus->size(); ++a) sum += g[a] * ((*plus)[a] - x[a]);
  *value = sum;
  return std::isfinite(sum);
}

// Central second differences of ψ(δ) = g·(Plus(x, δ) − x) on the piece's
// tangent range: ψ_ii = (ψ(he_i) + ψ(−he_i) − 2ψ(0))/h², and ψ_ij from the
// two diagonal points ±h(e_i + e_j) with the same error O(h²):
// ψ(h(e_i + e_j)) + ψ(−h(e_i + e_j)) = 2ψ(0) + h²(ψ_ii + 2ψ_ij + ψ_jj) + O(h⁴).
// h = ε^¼ balances that O(h²) with the rounding ε/h², ~1e-8 relative each.
bool AddSecondDifferences(const ceres::Manifold& manifold, const Piece& piece,
                          const double* x, const double* g,
                          Eigen::Ref<RowMajorMatrix> out) {
  const double h = std::pow(std::numeric_limits<double>::epsilon(), 0.25);
  const int t0 = piece.tangent_offset;
  const int n = piece.tangent_size;
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(manifold.TangentSize());
  Eigen::VectorXd plus(manifold.AmbientSize());
  double center;
  if (!PlusAlong(manifold, x, g, delta, &plus, &center)) return false;
  Eigen::VectorXd forward(n), backward(n);
  for (int i = 0; i < n; ++i) {
    delta[t0 + i] = h;
    if (!PlusAlong(manifold, x, g, delta, &plus, &forward[i])) return false;
    delta[t0 + i] = -h;
    if (!PlusAlong(manifold, x, g, delta, &plus, &backward[i])) return false;
    delta[t0 + i] = 0.0;
    out(t0 + i, t0 + i) += (forward[i] + backward[i] - 2.0 * center) / (h * h);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) {
      double diagonal_forward, diagonal_backward;
      delta[t0 + i] = delta[t0 + j] = h;
      if (!PlusAlong(manifold, x, g, delta, &plus, &diagonal_forward)) {
        return false;
      }
      delta[t0 + i] = delta[t0 + j] = -h;
      if (!PlusAlong(manifold, x, g, delta, &plus, &diagonal_backward)) {
        return false;
      }
      delta[t0 + i] = delta[t0 + j] = 0.0;
      const double value =
          (diagonal_forward + diagonal_backward - forward[i] - backward[i] -
           forward[j] - backward[j] + 2.0 * center) /
          (2.0 * h * h);
      out(t0 + i, t0 + j) += value;
      out(t0 + j, t0 + i) += value;
    }
  }
  return true;
}

}  // namespace

PlusCurvature::PlusCurvature(const ceres::Manifold* manifold)
    : manifold_(manifold) {
  if (manifold == nullptr) return;
  ambient_size_ = manifold->AmbientSize();
  tangent_size_ = manifold->TangentSize();
  if (!AppendPieces(Identify(*manifold), ambient_size_, tangent_size_, 0, 0,
                    &pieces_)) {
    exact_ = false;
    pieces_ = {MakePiece(Kind::kSecondDifferences, 0, ambient_size_, 0,
                         tangent_size_)};
  }
}

bool PlusCurvature::Evaluate(const double* x, const double* g,
                             double* out) const {
  Eigen::Map<RowMajorMatrix> c(out, tangent_size_, tangent_size_);
  c.setZero();
  for (const Piece& piece : pieces_) {
    const double* xp = x + piece.ambient_offset;
    const double* gp = g + piece.ambient_offset;
    const int t0 = piece.tangent_offset;
    switch (piece.kind) {
      case Kind::kGreatCircle: {
        double radial = 0.0;
        for (int a = 0; a < piece.ambient_size; ++a) radial += gp[a] * xp[a];
        for (int i = 0; i < piece.tangent_size; ++i) {
          c(t0 + i, t0 + i) -= piece.speed_squared * radial;
        }
        break;
      }
      case Kind::kSE2Translation: {
        // h = R(θ)ᵀ g_t; C(ρ_x, φ) = h_y/2, C(ρ_y, φ) = −h_x/2.
        const double cos_theta = std::cos(xp[2]);
        const double sin_theta = std::sin(xp[2]);
        const double hx = cos_theta * gp[0] + sin_theta * gp[1];
        const double hy = -sin_theta * gp[0] + cos_theta * gp[1];
        c(t0, t0 + 2) += 0.5 * hy;
        c(t0 + 2, t0) += 0.5 * hy;
        c(t0 + 1, t0 + 2) -= 0.5 * hx;
        c(t0 + 2, t0 + 1) -= 0.5 * hx;
        break;
      }
      case Kind::kSE3Translation: {
        // Eigen's toRotationMatrix is the map q * v of SE3Manifold::Plus,
        // also off the unit sphere.
        const Eigen::Matrix3d rotation =
            Eigen::Map<const Eigen::Quaterniond>(xp + 3).toRotationMatrix();
        const Eigen::Vector3d h =
            rotation.transpose() * Eigen::Map<const Eigen::Vector3d>(gp);
        const Eigen::Matrix3d coupling = 0.5 * Hat(h);
        c.block<3, 3>(t0, t0 + 3) += coupling;
        c.block<3, 3>(t0 + 3, t0) += coupling.transpose();
        break;
      }
      case Kind::kSecondDifferences:
        if (!AddSecondDifferences(*manifold_, piece, x, g, c)) return false;
        break;
    }
  }
  return true;
}

}  // namespace proxnlp::internal
