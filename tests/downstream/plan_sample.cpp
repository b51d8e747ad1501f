// Plans and verifies phplan's embedded sample scenario through the installed public headers,
// and certifies one Hermite path with the kernel alone. Exit code 0 when all of it holds.
#include <phplan/certificates.h>
#include <phplan/hermite.h>
#include <phplan/plan.h>
#include <phplan/verify.h>
#include <phplan/version.h>

#include <iostream>

int main() {
  const phplan::Scenario scenario =
      phplan::parse_scenario(phplan::parse_json_text(phplan::default_scenario_json(), "(sample)"));
  const phplan::PlanReport report = phplan::plan_scenario(scenario, {});
  const phplan::Verification verification = phplan::verify_report(scenario, report);

  const phplan::PHQuintic<double> path =
      phplan::hermite_least_energy(phplan::pose_hermite({0, 0, 0}, {20, 5, 0}, 20, 20));
  const phplan::CurvatureCertificate curvature = phplan::certify_curvature(path, 1.0 / 3);

  std::cout << "phplan " << PHPLAN_VERSION << ": " << scenario.name << " " << report.status << ", common length "
            << report.common_length.value_or(0) << ", verify " << (verification.ok() ? "ok" : "FAILED")
            << "; Hermite path max |kappa| <= " << curvature.upper << (curvature.certified ? " certified" : "")
            << "\n";
  return report.status == "solved" && verification.ok() && curvature.certified ? 0 : 1;
}
