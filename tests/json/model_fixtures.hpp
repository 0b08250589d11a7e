// Hand-built models for the JSON tests: the report's Table 8 two-axle deck as a Run.
#pragma once

#include "deck/model.hpp"

namespace dynalist::json::testing {

inline deck::Run table8_run() {
  deck::Run run;
  run.job.had_separators = true;
  run.job.had_end_of_information = true;
  int card = 0;
  for (const char* t : {"$SEQUENCE,CAS.", "$CHARGE,57901R3-001.", "JOB,CM250000,T300,P6.",
                        "ATTACH(LGO,CASB)", "SET(0)", "LOAD(LGO)", "NOGO.", "TEMP."}) {
    run.job.control_cards.push_back({++card, t});
  }
  run.job.job = deck::JobCard{"JOB", 0250000, 0300, 6, 3};
  run.title = "TWO TRUCK AND SINGLE BODY VEHICLE TEST *** RUN BY J.J. LANZA";
  run.title_card = 10;

  deck::Segment1 s1;
  s1.newtap = 0;
  deck::Component& truck = s1.component;
  truck.comnam = 1.0;
  truck.nj = 4;
  truck.ncon = 2;
  truck.nfree = 2;
  truck.amass = deck::Matrix(4, 4);
  truck.amass(0, 0) = 60.0;
  truck.amass(1, 1) = 290.0;
  truck.damp = deck::Matrix(4, 4);
  truck.damp(0, 0) = 1.33E4;
  truck.damp(1, 1) = 8.33E4;
  truck.stiff = deck::Matrix(4, 4);
  const double k[4][4] = {{5E5, -6E6, -5E5, 0},
                          {2.82E5, 3E7, 0, -3E7},
                          {-5E5, 0, 5E5, 0},
                          {0, -3E7, 0, 3E7}};  // k[i][j] = STIFF(i+1, j+1)
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) truck.stiff(i, j) = k[i][j];
  truck.phi = deck::Matrix(4, 4);
  truck.phi(0, 2) = truck.phi(1, 3) = truck.phi(2, 0) = truck.phi(3, 1) = 1.0;
  truck.ncorcn = {1, 2};
  deck::Step step1;
  step1.body = s1;
  run.steps.push_back(step1);

  deck::Segment1 s1b;
  s1b.newtap = 1;
  deck::Component& body = s1b.component;
  body.comnam = 2.0;
  body.nj = 2;
  body.nrigs = 2;
  body.amass = deck::Matrix(2, 2);
  body.amass(0, 0) = 250.0;
  body.amass(1, 1) = 2800.0;
  body.damp = deck::Matrix(2, 2);
  body.stiff = deck::Matrix(2, 2);
  body.phi = deck::Matrix(2, 2);
  body.phi(0, 0) = body.phi(1, 1) = 1.0;
  deck::Step step2;
  step2.body = s1b;
  run.steps.push_back(step2);

  deck::Segment2 s2;
  s2.nmode2 = {4, 0};
  s2.modes = {{1, 2, 3, 4}, {}};
  deck::Step step3;
  step3.body = s2;
  run.steps.push_back(step3);

  deck::Segment3 s3;
  s3.ncomp = 3;
  s3.nrowg = 4;
  s3.prenam = {1.0, 2.0, 1.0};
  s3.g = deck::Matrix(4, 10);
  s3.g(0, 2) = s3.g(1, 3) = s3.g(2, 8) = s3.g(3, 9) = 1.0;
  s3.g(0, 4) = -1;
  s3.g(2, 4) = -1;
  s3.g(0, 5) = -4;
  s3.g(1, 5) = -1;
  s3.g(2, 5) = 4;
  s3.g(3, 5) = -1;
  s3.iarang = {1, 2, 7, 8, 5, 6, 3, 4, 9, 10};
  deck::Step step4;
  step4.body = s3;
  run.steps.push_back(step4);

  deck::Step stop;
  stop.body = deck::Stop{};
  run.steps.push_back(stop);
  return run;
}

}  // namespace dynalist::json::testing
