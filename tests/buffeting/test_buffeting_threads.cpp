// The whole buffeting response (loads, integration, monitor histories, envelope) is the same bits
// for any thread count: the threaded parts work on blocks of a fixed size, so a record several
// blocks long (6,001 samples: three force-product blocks, twelve force-term blocks) checks that
// the split into blocks, not the number of threads, decides every sum.
#include <boost/test/unit_test.hpp>

#include <cstring>
#include <utility>

#include "buffeting_test_util.hpp"
#include "wvbi/buffeting/buffeting_run.hpp"

using namespace wvbi;
using namespace wvbi::buffeting;

namespace {

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(buffeting_threads)

BOOST_AUTO_TEST_CASE(response_is_the_same_bits_for_any_thread_count) {
  const buffeting_test::Deck d = buffeting_test::three_span_deck(20);
  const wind::WindFile w = buffeting_test::synthetic_wind(23, -5, 105, 25.0, 60, 0.01, 6001, 2.0);
  BuffetingConfig c;
  c.coefficients = buffeting_test::box_girder();
  c.deck_set = "DECK";
  c.envelope_set = "DECK";
  c.forces.ramp_s = 5;
  c.monitor_nodes = {11, 21};
  const BuffetingResult r1 = run_buffeting(c, d.basis, w, {*c.coefficients}, nullptr, 1);
  BOOST_TEST_REQUIRE(r1.modal.q.cols() == 6001);
  BOOST_TEST_REQUIRE(r1.envelope.max.size() > 0);
  BOOST_TEST(r1.modal.q.cwiseAbs().maxCoeff() > 0.0);  // a response, not all zeros
  for (int threads : {2, 3, 5}) {
    const BuffetingResult r = run_buffeting(c, d.basis, w, {*c.coefficients}, nullptr, threads);
    BOOST_TEST_MESSAGE(threads << " threads against 1: q, q', q'', monitor, envelope compared bit for bit");
    BOOST_TEST(same_bits(r.modal.q, r1.modal.q));
    BOOST_TEST(same_bits(r.modal.qd, r1.modal.qd));
    BOOST_TEST(same_bits(r.modal.qdd, r1.modal.qdd));
    BOOST_TEST(same_bits(r.monitor.displacement, r1.monitor.displacement));
    BOOST_TEST(same_bits(r.monitor.acceleration, r1.monitor.acceleration));
    for (auto [a, b] : {std::pair{&r.envelope.max, &r1.envelope.max}, std::pair{&r.envelope.min, &r1.envelope.min},
                        std::pair{&r.envelope.peak, &r1.envelope.peak}, std::pair{&r.envelope.std, &r1.envelope.std},
                        std::pair{&r.envelope.rms, &r1.envelope.rms}})
      BOOST_TEST(same_bits(*a, *b));
  }
}

BOOST_AUTO_TEST_SUITE_END()
