# The four blade-pitch inputs the plant takes, rad of blade pitch.
# Signs (docs/conventions.md): collective + = more thrust (up); lon_cyclic + = nose-up pitch
# acceleration; lat_cyclic + = right-roll acceleration; tail_collective + = nose-right yaw acceleration.
float64 collective                # main rotor collective pitch, rad
float64 lon_cyclic                # longitudinal cyclic pitch, rad
float64 lat_cyclic                # lateral cyclic pitch, rad
float64 tail_collective           # tail rotor collective pitch, rad
