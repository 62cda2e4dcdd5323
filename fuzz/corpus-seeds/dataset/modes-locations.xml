<?xml version="1.0" encoding="UTF-8"?>
<!-- One robot; it waits at one of two locations, in one of two power modes, and reaches its
     fixed-length work by the movement that starts there. cellc's tests enumerate the choices. -->
<dataset>
	<name>modes and locations</name>
	<instance>
		<name>waiting choice</name>
		<desc>one robot, two waiting locations, two power modes</desc>
		<robots>
			<robot>
				<name>r0</name>
				<activities>
					<static-activity aid="0" last_in_cycle="true">
						<desc>wait</desc>
						<min-duration>0</min-duration>
						<max-duration>20</max-duration>
						<locations>
							<location lid="0">
								<point>0</point>
								<location-dependent-power-consumption>
									<consumption pid="0" input_power="420" />
									<consumption pid="1" input_power="90" />
								</location-dependent-power-consumption>
							</location>
							<location lid="1">
								<point>1</point>
							</location>
						</locations>
					</static-activity>
					<static-activity aid="1">
						<desc>work</desc>
						<min-duration>2</min-duration>
						<max-duration>2</max-duration>
						<locations>
							<location lid="0">
								<point>2</point>
								<location-dependent-power-consumption>
									<consumption pid="0" input_power="900" />
								</location-dependent-power-consumption>
							</location>
						</locations>
					</static-activity>
					<dynamic-activity aid="2">
						<movements>
							<movement mid="0">
								<from-point>0</from-point>
								<to-point>2</to-point>
								<min-duration>1</min-duration>
								<max-duration>6</max-duration>
								<energy-function>
									<monomial degree="-1" coeff="300" />
									<monomial degree="0" coeff="20" />
									<monomial degree="1" coeff="150" />
								</energy-function>
							</movement>
							<movement mid="1">
								<from-point>1</from-point>
								<to-point>2</to-point>
								<min-duration>1.5</min-duration>
								<max-duration>6</max-duration>
								<energy-function>
									<monomial degree="-1" coeff="60" />
									<monomial degree="0" coeff="10" />
									<monomial degree="1" coeff="150" />
								</energy-function>
							</movement>
						</movements>
					</dynamic-activity>
					<dynamic-activity aid="3">
						<movements>
							<movement mid="0">
								<from-point>2</from-point>
								<to-point>0</to-point>
								<min-duration>1</min-duration>
								<max-duration>6</max-duration>
								<energy-function>
									<monomial degree="-1" coeff="250" />
									<monomial degree="0" coeff="5" />
									<monomial degree="1" coeff="150" />
								</energy-function>
							</movement>
							<movement mid="1">
								<from-point>2</from-point>
								<to-point>1</to-point>
								<min-duration>1</min-duration>
								<max-duration>5</max-duration>
								<energy-function>
									<monomial degree="-1" coeff="80" />
									<monomial degree="1" coeff="150" />
								</energy-function>
							</movement>
						</movements>
					</dynamic-activity>
				</activities>
				<power-saving-modes>
					<power-mode pid="0">
						<!-- motors -->
						<minimal-idle-time>0</minimal-idle-time>
						<expected-input-power>400</expected-input-power>
					</power-mode>
					<power-mode pid="1">
						<name>brakes</name>
						<minimal-idle-time>3</minimal-idle-time>
						<expected-input-power>80</expected-input-power>
					</power-mode>
				</power-saving-modes>
			</robot>
		</robots>
		<production-cycle-time>10</production-cycle-time>
	</instance>
</dataset>
