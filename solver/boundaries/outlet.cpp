// Outlet buffer (docs/open_boundaries.md section 4): fluid that crosses the outlet line x0 into
// the buffer [x0, x1] leaves the domain (booked as mass out) and from then on keeps the
// velocity and density it had when it crossed (its rates are zero but dx/dt = u): the fluid
// upstream of x0 still sees a full kernel support of fluid at the state of its outflow, no
// wall and no hole. A buffer particle is removed when it leaves the buffer region. This is an
// outflow buffer as in Federico et al. 2012 (Eur. J. Mech. B 34) with the quantities held
// rather than extrapolated (Tafuni et al. 2018, CMAME 342, extrapolate them from mirrored
// ghost nodes), removed on leaving like SPHinXsys's DisposerOutflowDeletion; the non-reflecting
// outlet of Negi, Ramachandran & Haftu 2020 (CMAME 367) is not implemented
// (docs/open_boundaries.md).
#include "boundaries/open_boundary.hpp"

namespace nappe {

namespace {

class Outlet final : public OpenBoundary {
 public:
  Outlet(const TypedTable& spec, std::uint8_t zone) : OpenBoundary(spec, zone), r_(rect_of(spec)) {}

  void impose(const Particles& ps, std::size_t i, Rates& r) const override {
    r.dx[i] = ps.u[i];
    r.dy[i] = ps.v[i];
    r.du[i] = r.dv[i] = r.drho[i] = 0.0;
  }

  bool exchange(Particles& ps, const BoundaryContext& ctx) override {
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == Kind::fluid && ps.zone[i] == 0 && r_.contains(ps.x[i], ps.y[i])) {
        ps.zone[i] = zone_;  // it leaves the domain here
        book_outflow(ctx.ledger, ps, i);
      }
    return remove_where(ps, [&](std::size_t i) { return ps.zone[i] == zone_ && !r_.contains(ps.x[i], ps.y[i]); });
  }

 private:
  const Rect r_;
};

std::unique_ptr<OpenBoundary> make(const TypedTable& s, const Case&, std::uint8_t zone) {
  return std::make_unique<Outlet>(s, zone);
}

const BoundaryType kType{
    .name = "outlet",
    .doc =
        "outflow buffer downstream of the outlet line x0: fluid entering it leaves the domain and keeps its velocity "
        "and density; removed when it leaves the buffer",
    .keys = {required(
        "rect", ParamKind::vector, "m",
        "[x0, y0, x1, y1]: the buffer (x1 - x0 >= kernel support), x0 the outlet line, downstream of every inlet")},
    .make = &make,
    .role = BoundaryRole::outlet,
};
const Registrar<BoundaryType> reg{kType};

}  // namespace

}  // namespace nappe
