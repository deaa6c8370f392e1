#include "syncopt/model/cvode_vector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace syncopt::model::cvode {

namespace {

struct Content {
  sunindextype n = 0;
  double* data = nullptr;
  bool owns = false;
};

Content& of(N_Vector v) { return *static_cast<Content*>(v->content); }
double* at(N_Vector v) { return of(v).data; }
sunindextype size(N_Vector v) { return of(v).n; }

void set_ops(N_Vector v);

N_Vector make(sunindextype n, double* data, bool owns, SUNContext context) {
  N_Vector v = N_VNewEmpty(context);
  if (!v) return nullptr;
  set_ops(v);
  auto* content = new Content{n, data, owns};
  if (owns && n > 0) content->data = static_cast<double*>(std::calloc(static_cast<std::size_t>(n), sizeof(double)));
  v->content = content;
  return v;
}

// ---- construction --------------------------------------------------------------------------

N_Vector_ID vector_id(N_Vector) { return SUNDIALS_NVEC_CUSTOM; }
N_Vector clone_empty(N_Vector w) { return make(size(w), nullptr, false, w->sunctx); }
N_Vector clone(N_Vector w) { return make(size(w), nullptr, true, w->sunctx); }
void destroy(N_Vector v) {
  if (!v) return;
  if (v->content) {
    if (of(v).owns) std::free(of(v).data);
    delete &of(v);
    v->content = nullptr;
  }
  N_VFreeEmpty(v);
}
void space(N_Vector v, sunindextype* real_words, sunindextype* integer_words) {
  *real_words = size(v);
  *integer_words = 1;
}
double* array_pointer(N_Vector v) { return at(v); }
void set_array_pointer(double* data, N_Vector v) {
  if (size(v) > 0) of(v).data = data; // as the serial vector: ownership is unchanged
}
sunindextype length(N_Vector v) { return size(v); }

// ---- element-wise kernels (outputs may alias inputs: each element is read before written) ---

void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double *xd = at(x), *yd = at(y);
  double* zd = at(z);
  for (sunindextype i = 0, n = size(x); i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}
void constant(double c, N_Vector z) { std::fill(at(z), at(z) + size(z), c); }
void product(N_Vector x, N_Vector y, N_Vector z) {
  for (sunindextype i = 0, n = size(x); i < n; ++i) at(z)[i] = at(x)[i] * at(y)[i];
}
void divide(N_Vector x, N_Vector y, N_Vector z) {
  for (sunindextype i = 0, n = size(x); i < n; ++i) at(z)[i] = at(x)[i] / at(y)[i];
}
void scale(double c, N_Vector x, N_Vector z) {
  for (sunindextype i = 0, n = size(x); i < n; ++i) at(z)[i] = c * at(x)[i];
}
void absolute(N_Vector x, N_Vector z) {
  for (sunindextype i = 0, n = size(x); i < n; ++i) at(z)[i] = std::abs(at(x)[i]);
}
void inverse(N_Vector x, N_Vector z) {
  for (sunindextype i = 0, n = size(x); i < n; ++i) at(z)[i] = 1.0 / at(x)[i];
}
void add_constant(N_Vector x, double b, N_Vector z) {
  for (sunindextype i = 0, n = size(x); i < n; ++i) at(z)[i] = at(x)[i] + b;
}
void compare(double c, N_Vector x, N_Vector z) {
  for (sunindextype i = 0, n = size(x); i < n; ++i) at(z)[i] = std::abs(at(x)[i]) >= c ? 1.0 : 0.0;
}
booleantype inverse_test(N_Vector x, N_Vector z) {
  bool all_nonzero = true;
  for (sunindextype i = 0, n = size(x); i < n; ++i) {
    if (at(x)[i] == 0.0) all_nonzero = false;
    else at(z)[i] = 1.0 / at(x)[i];
  }
  return all_nonzero ? SUNTRUE : SUNFALSE;
}
// c_i = 2: x_i > 0, 1: x_i >= 0, -1: x_i <= 0, -2: x_i < 0; m_i = 1 where violated.
booleantype constraint_mask(N_Vector c, N_Vector x, N_Vector m) {
  bool all_met = true;
  for (sunindextype i = 0, n = size(x); i < n; ++i) {
    const double ci = at(c)[i], xi = at(x)[i];
    const bool violated = (ci == 2.0 && xi <= 0.0) || (ci == 1.0 && xi < 0.0) || (ci == -1.0 && xi > 0.0) ||
                          (ci == -2.0 && xi >= 0.0);
    at(m)[i] = violated ? 1.0 : 0.0;
    if (violated) all_met = false;
  }
  return all_met ? SUNTRUE : SUNFALSE;
}

// ---- reductions ----------------------------------------------------------------------------

double dot(N_Vector x, N_Vector y) {
  double s = 0;
  for (sunindextype i = 0, n = size(x); i < n; ++i) s += at(x)[i] * at(y)[i];
  return s;
}
double max_norm(N_Vector x) {
  double m = 0;
  for (sunindextype i = 0, n = size(x); i < n; ++i) m = std::max(m, std::abs(at(x)[i]));
  return m;
}
double weighted_square_sum(N_Vector x, N_Vector w) {
  double s = 0;
  for (sunindextype i = 0, n = size(x); i < n; ++i) {
    const double p = at(x)[i] * at(w)[i];
    s += p * p;
  }
  return s;
}
double weighted_square_sum_masked(N_Vector x, N_Vector w, N_Vector id) {
  double s = 0;
  for (sunindextype i = 0, n = size(x); i < n; ++i)
    if (at(id)[i] > 0.0) {
      const double p = at(x)[i] * at(w)[i];
      s += p * p;
    }
  return s;
}
double wrms_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(size(x))); }
double wrms_norm_masked(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_masked(x, w, id) / static_cast<double>(size(x)));
}
double minimum(N_Vector x) {
  double m = std::numeric_limits<double>::max();
  for (sunindextype i = 0, n = size(x); i < n; ++i) m = std::min(m, at(x)[i]);
  return m;
}
double weighted_l2_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w)); }
double l1_norm(N_Vector x) {
  double s = 0;
  for (sunindextype i = 0, n = size(x); i < n; ++i) s += std::abs(at(x)[i]);
  return s;
}
double min_quotient(N_Vector num, N_Vector denom) {
  double m = std::numeric_limits<double>::max(); // BIG_REAL when no denominator is non-zero
  for (sunindextype i = 0, n = size(num); i < n; ++i)
    if (at(denom)[i] != 0.0) m = std::min(m, at(num)[i] / at(denom)[i]);
  return m;
}

// ---- fused kernels: CVODE's predictor and corrector call these with several vectors ---------

int linear_combination(int count, double* c, N_Vector* x, N_Vector z) {
  double* zd = at(z);
  for (sunindextype i = 0, n = size(z); i < n; ++i) {
    double s = 0;
    for (int k = 0; k < count; ++k) s += c[k] * at(x[k])[i];
    zd[i] = s;
  }
  return 0;
}
int scale_add_multi(int count, double* a, N_Vector x, N_Vector* y, N_Vector* z) {
  const double* xd = at(x);
  for (int k = 0; k < count; ++k) {
    const double *yd = at(y[k]);
    double* zd = at(z[k]);
    for (sunindextype i = 0, n = size(x); i < n; ++i) zd[i] = a[k] * xd[i] + yd[i];
  }
  return 0;
}

void set_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvgetvectorid = vector_id;
  ops->nvclone = clone;
  ops->nvcloneempty = clone_empty;
  ops->nvdestroy = destroy;
  ops->nvspace = space;
  ops->nvgetarraypointer = array_pointer;
  ops->nvsetarraypointer = set_array_pointer;
  ops->nvgetlength = length;
  ops->nvgetlocallength = length;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = divide;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot;
  ops->nvmaxnorm = max_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwrmsnormmask = wrms_norm_masked;
  ops->nvmin = minimum;
  ops->nvwl2norm = weighted_l2_norm;
  ops->nvl1norm = l1_norm;
  ops->nvcompare = compare;
  ops->nvinvtest = inverse_test;
  ops->nvconstrmask = constraint_mask;
  ops->nvminquotient = min_quotient;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvdotprodlocal = dot;
  ops->nvmaxnormlocal = max_norm;
  ops->nvminlocal = minimum;
  ops->nvl1normlocal = l1_norm;
  ops->nvinvtestlocal = inverse_test;
  ops->nvconstrmasklocal = constraint_mask;
  ops->nvminquotientlocal = min_quotient;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwsqrsummasklocal = weighted_square_sum_masked;
}

} // namespace

N_Vector new_vector(sunindextype n, SUNContext context) { return make(n, nullptr, true, context); }

N_Vector wrap_vector(sunindextype n, double* data, SUNContext context) { return make(n, data, false, context); }

} // namespace syncopt::model::cvode
