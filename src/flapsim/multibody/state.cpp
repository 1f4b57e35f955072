// multibody: Data workspace allocation (see state.hpp).
#include "flapsim/multibody/state.hpp"

namespace flapsim::multibody {

Data::Data(const Model& m) : ldlt(static_cast<Eigen::Index>(m.free.size())) {
  const std::size_t n = m.frames.size();
  R_I.assign(n, Mat3::Identity());
  for (auto* v : {&p_I, &axis_I, &w_I, &v_I, &dw_I, &a_I, &c_I, &f_I, &n_I, &fext_I, &next_I, &ch})
    v->assign(n, Vec3::Zero());
  Ic_I.assign(n, Mat3::Zero());
  cI.assign(n, Mat3::Zero());
  cm.assign(n, 0.0);
  M = MatX::Zero(m.nq, m.nq);
  tau = VecX::Zero(m.nq);
  qdd = VecX::Zero(m.nq);
  rate = VecX::Zero(m.nq);
  q_applied = VecX::Zero(m.nq);
  qdd_tmp = VecX::Zero(m.nq);
  const int nf = static_cast<int>(m.free.size());
  Mff = MatX::Zero(nf, nf);
  rhs_f = VecX::Zero(nf);
  scale_f = VecX::Ones(nf);
  // Sets every member of the factorisation: a never-computed Eigen::LDLT leaves its info
  // uninitialised, and copying a Data (a checkpoint does) would read it.
  ldlt.compute(Mff);
  aba_IA.assign(n, Mat6::Zero());
  for (auto* v : {&aba_pA, &aba_U, &aba_c, &aba_V, &aba_a, &aba_S}) v->assign(n, Vec6::Zero());
  aba_D.assign(n, 0.0);
  aba_u.assign(n, 0.0);
}

}  // namespace flapsim::multibody
