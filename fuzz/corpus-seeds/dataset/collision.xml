<?xml version="1.0" encoding="UTF-8"?>
<!-- Two robots with fixed durations. Robot a works at one of two locations; the cheap one
     collides with robot b's work place. Two time lags fix b's work 9 s after a's, so with a
     period of 10 s the two meet only across the cycle boundary (b's work in the previous cycle
     overlaps a's). A hand-over pair ties the alternatives. -->
<dataset>
	<instance>
		<name>collision across the period</name>
		<robots>
			<robot>
				<name>a</name>
				<activities>
					<static-activity aid="0" last_in_cycle="true">
						<min-duration>0</min-duration>
						<max-duration>20</max-duration>
						<locations><location lid="0"><point>0</point></location></locations>
					</static-activity>
					<static-activity aid="1">
						<min-duration>3</min-duration>
						<max-duration>3</max-duration>
						<locations>
							<location lid="0"><point>1</point>
								<location-dependent-power-consumption><consumption pid="0" input_power="100" /></location-dependent-power-consumption>
							</location>
							<location lid="1"><point>2</point>
								<location-dependent-power-consumption><consumption pid="0" input_power="300" /></location-dependent-power-consumption>
							</location>
						</locations>
					</static-activity>
					<dynamic-activity aid="2"><movements>
						<movement mid="0"><from-point>0</from-point><to-point>1</to-point><min-duration>1</min-duration><max-duration>1</max-duration>
							<energy-function><monomial degree="0" coeff="10" /></energy-function></movement>
						<movement mid="1"><from-point>0</from-point><to-point>2</to-point><min-duration>1</min-duration><max-duration>1</max-duration>
							<energy-function><monomial degree="0" coeff="12" /></energy-function></movement>
					</movements></dynamic-activity>
					<dynamic-activity aid="3"><movements>
						<movement mid="0"><from-point>1</from-point><to-point>0</to-point><min-duration>1</min-duration><max-duration>1</max-duration>
							<energy-function><monomial degree="0" coeff="10" /></energy-function></movement>
						<movement mid="1"><from-point>2</from-point><to-point>0</to-point><min-duration>1</min-duration><max-duration>1</max-duration>
							<energy-function><monomial degree="0" coeff="12" /></energy-function></movement>
					</movements></dynamic-activity>
				</activities>
				<power-saving-modes>
					<power-mode pid="0"><minimal-idle-time>0</minimal-idle-time><expected-input-power>50</expected-input-power></power-mode>
				</power-saving-modes>
			</robot>
			<robot>
				<name>b</name>
				<activities>
					<static-activity aid="4" last_in_cycle="true">
						<min-duration>0</min-duration>
						<max-duration>20</max-duration>
						<locations><location lid="0"><point>3</point></location></locations>
					</static-activity>
					<static-activity aid="5">
						<min-duration>3</min-duration>
						<max-duration>3</max-duration>
						<locations><location lid="0"><point>4</point>
							<location-dependent-power-consumption><consumption pid="0" input_power="100" /></location-dependent-power-consumption>
						</location></locations>
					</static-activity>
					<dynamic-activity aid="6"><movements>
						<movement mid="0"><from-point>3</from-point><to-point>4</to-point><min-duration>1</min-duration><max-duration>1</max-duration>
							<energy-function><monomial degree="0" coeff="10" /></energy-function></movement>
					</movements></dynamic-activity>
					<dynamic-activity aid="7"><movements>
						<movement mid="0"><from-point>4</from-point><to-point>3</to-point><min-duration>1</min-duration><max-duration>1</max-duration>
							<energy-function><monomial degree="0" coeff="10" /></energy-function></movement>
					</movements></dynamic-activity>
				</activities>
				<power-saving-modes>
					<power-mode pid="0"><minimal-idle-time>0</minimal-idle-time><expected-input-power>50</expected-input-power></power-mode>
				</power-saving-modes>
			</robot>
		</robots>
		<inter-robot-operations>
			<operation oid="0">
				<name>synchronised work</name>
				<time-compatibility>
					<time-lag><from-activity>1</from-activity><to-activity>5</to-activity><length>9</length><height>0</height></time-lag>
					<time-lag><from-activity>5</from-activity><to-activity>1</to-activity><length>-9</length><height>0</height></time-lag>
				</time-compatibility>
			</operation>
		</inter-robot-operations>
		<collision-zones>
			<collision-pair>
				<location aid="1" lid="0" />
				<location aid="5" lid="0" />
			</collision-pair>
		</collision-zones>
		<production-cycle-time>10</production-cycle-time>
	</instance>
</dataset>
