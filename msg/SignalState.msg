# State of one traffic light (SUMO tlLogic).
Header header
string id
string state             # one character per link index (SUMO: G g y r ...)
int32 phase
float64 next_switch      # [s] simulation time of the next phase change
