# A planned trajectory with how it was obtained.
Header header                    # stamp: the planning time
coopdrive/TrajectoryPoint[] points
string source                    # optimal | shifted_previous | braking
string solver_status             # Ipopt's status in words
int32 iterations
float64 solve_time_ms            # [ms] wall time
bool deadline_missed             # the solve took longer than solver.cpu_budget
bool safety_braking              # the stop point was closer than the car can stop: braking at the OCP's limit to the nearest reachable stop
float64 objective
