#include "safeite/qd/mpi_evaluator.hpp"

#include "safeite/core/error.hpp"

namespace safeite::qd {

void MpiCodec<Evaluation>::put(MpiWriter& w, const Evaluation& e) {
  w.put<std::uint8_t>(e.valid ? 1 : 0);
  w.put<double>(e.objective);
  MpiCodec<std::vector<double>>::put(w, e.descriptor);
  MpiCodec<std::vector<double>>::put(w, e.measures);
  MpiCodec<std::string>::put(w, e.reason);
}

void MpiCodec<Evaluation>::get(MpiReader& r, Evaluation& e) {
  e.valid = r.get<std::uint8_t>() != 0;
  e.objective = r.get<double>();
  MpiCodec<std::vector<double>>::get(r, e.descriptor);
  MpiCodec<std::vector<double>>::get(r, e.measures);
  MpiCodec<std::string>::get(r, e.reason);
}

EvaluationFunction MpiEvaluator::checked(EvaluationFunction function) {
  if (!function) throw InvalidArgument("MpiEvaluator: empty evaluation function");
  return function;
}

MpiEvaluator::MpiEvaluator(MPI_Comm comm, EvaluationFunction function, std::size_t chunk)
    : farm_(comm, checked(std::move(function)), chunk, "evaluation") {}

void MpiEvaluator::evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                            std::vector<Evaluation>& results) {
  if (!is_root())
    throw StateError("MpiEvaluator::evaluate: only rank 0 evaluates batches; workers call serve()");
  farm_.run(solutions, first_eval_index, results);
}

}  // namespace safeite::qd
