// A non-owning reference to a callable, for the callbacks the numerical
// kernels take (a matrix-vector product, a preconditioner, a merit along a
// step). std::function owns a copy of its callable and allocates when the
// callable outgrows its small buffer (a lambda capturing more than two
// references does), which would put a heap allocation into every Newton
// iteration; a FunctionRef stores a pointer to the caller's callable and a
// trampoline, and never allocates.
//
// The referenced callable must outlive the FunctionRef: pass lambdas as
// arguments, do not store a FunctionRef made from a temporary.

#ifndef PROXNLP_SRC_FUNCTION_REF_H_
#define PROXNLP_SRC_FUNCTION_REF_H_

#include <type_traits>
#include <utility>

namespace proxnlp::internal {

template <typename Signature>
class FunctionRef;

template <typename Result, typename... Args>
class FunctionRef<Result(Args...)> {
 public:
  template <typename Callable,
            typename = std::enable_if_t<!std::is_same_v<
                std::remove_cv_t<std::remove_reference_t<Callable>>,
                FunctionRef>>>
  // NOLINTNEXTLINE(google-explicit-constructor): a reference converts.
  FunctionRef(Callable&& callable)
      : callable_(const_cast<void*>(static_cast<const void*>(&callable))),
        call_([](void* callable, Args... args) -> Result {
          return (*static_cast<std::remove_reference_t<Callable>*>(callable))(
              std::forward<Args>(args)...);
        }) {}

  Result operator()(Args... args) const {
    return call_(callable_, std::forward<Args>(args)...);
  }

 private:
  void* callable_;
  Result (*call_)(void*, Args...);
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_FUNCTION_REF_H_
