# One channel of a FESO-SMC / ESO-SMC / SMC loop (docs/control.md for the symbols).
string name                       # channel name, e.g. "roll", "x", "vx"
float64 reference                 # target x_g of this channel (unit of the channel)
float64 measurement               # measured y = x1 (unit of the channel)
float64 x1_hat                    # observer estimate of x1 (NaN for smc: no observer)
float64 x2_hat                    # observer estimate of x2 = dx1/dt
float64 x3_hat                    # observer estimate of the total disturbance x3
float64 beta1                     # observer gains in use now (eq. 16)
float64 beta2
float64 beta3
float64 s                         # sliding variable (eq. 19, or eq. 5 for smc)
float64 u                         # controller output before the output mapping (unit of the channel's u)
