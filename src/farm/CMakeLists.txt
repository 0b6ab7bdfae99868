# farm: job folders for a render farm (Slurm): the settings, the sbatch scripts, the plan of
# what to (re)submit, and the scheduler seam that runs sbatch/squeue/scancel.
pf_add_room(farm ROOMS core LIBS fmt::fmt nlohmann_json::nlohmann_json SOURCES
  farm_job.cpp
  farm_plan.cpp
  process.cpp
  slurm.cpp
)
pf_add_test(farm_test LINKS pf_farm SOURCES farm_job_test.cpp)
