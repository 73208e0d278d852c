float64 from             # [m] upstream of the stop line
float64 to               # [m] (> from)
float64 speed            # [m/s] advised speed, 0 = no advice
