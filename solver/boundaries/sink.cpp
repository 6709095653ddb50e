// Sink region (docs/open_boundaries.md section 5): fluid of the domain found inside the region
// after a step is removed and booked as mass out. Unlike an outlet it leaves no buffer: the
// fluid around it sees a hole, so a sink belongs where the flow no longer matters upstream,
// e.g. under a free nappe, to keep the tailwater below the crest so that the nappe stays free
// (SPHinXsys's disposer without a buffer).
#include "boundaries/open_boundary.hpp"

namespace nappe {

namespace {

class Sink final : public OpenBoundary {
 public:
  Sink(const TypedTable& spec, std::uint8_t zone) : OpenBoundary(spec, zone), r_(rect_of(spec)) {}

  bool exchange(Particles& ps, const BoundaryContext& ctx) override {
    return remove_where(ps, [&](std::size_t i) {
      if (ps.kind[i] != Kind::fluid || ps.zone[i] != 0 || !r_.contains(ps.x[i], ps.y[i])) return false;
      book_outflow(ctx.ledger, ps, i);
      return true;
    });
  }

 private:
  const Rect r_;
};

std::unique_ptr<OpenBoundary> make(const TypedTable& s, const Case&, std::uint8_t zone) {
  return std::make_unique<Sink>(s, zone);
}

const BoundaryType kType{
    .name = "sink",
    .doc = "region whose fluid is removed after each step (no buffer: for a tailwater that must stay low)",
    .keys = {required("rect", ParamKind::vector, "m", "[x0, y0, x1, y1]: the region")},
    .make = &make,
    .role = BoundaryRole::sink,
};
const Registrar<BoundaryType> reg{kType};

}  // namespace

}  // namespace nappe
