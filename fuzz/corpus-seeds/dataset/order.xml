<?xml version="1.0" encoding="UTF-8"?>
<!-- One robot visits two work stations in either order; the movements (with from_aid/to_aid)
     say which orders exist and what each costs. -->
<dataset>
	<instance>
		<name>order choice</name>
		<robots>
			<robot>
				<name>r0</name>
				<activities>
					<static-activity aid="0" last_in_cycle="true">
						<min-duration>0</min-duration>
						<max-duration>30</max-duration>
						<locations><location lid="0"><point>0</point></location></locations>
					</static-activity>
					<static-activity aid="1">
						<min-duration>1</min-duration>
						<max-duration>1</max-duration>
						<locations><location lid="0"><point>1</point>
							<location-dependent-power-consumption><consumption pid="0" input_power="200" /></location-dependent-power-consumption>
						</location></locations>
					</static-activity>
					<static-activity aid="2">
						<min-duration>1</min-duration>
						<max-duration>1</max-duration>
						<locations><location lid="0"><point>2</point>
							<location-dependent-power-consumption><consumption pid="0" input_power="200" /></location-dependent-power-consumption>
						</location></locations>
					</static-activity>
					<dynamic-activity aid="10"><movements from_aid="0" to_aid="1"><movement mid="0">
						<from-point>0</from-point><to-point>1</to-point><min-duration>0.5</min-duration><max-duration>5</max-duration>
						<energy-function><monomial degree="-1" coeff="100" /><monomial degree="1" coeff="60" /></energy-function>
					</movement></movements></dynamic-activity>
					<dynamic-activity aid="11"><movements from_aid="0" to_aid="2"><movement mid="0">
						<from-point>0</from-point><to-point>2</to-point><min-duration>0.5</min-duration><max-duration>5</max-duration>
						<energy-function><monomial degree="-1" coeff="180" /><monomial degree="1" coeff="60" /></energy-function>
					</movement></movements></dynamic-activity>
					<dynamic-activity aid="12"><movements from_aid="1" to_aid="2"><movement mid="0">
						<from-point>1</from-point><to-point>2</to-point><min-duration>0.5</min-duration><max-duration>5</max-duration>
						<energy-function><monomial degree="-1" coeff="90" /><monomial degree="0" coeff="4" /><monomial degree="1" coeff="70" /></energy-function>
					</movement></movements></dynamic-activity>
					<dynamic-activity aid="13"><movements from_aid="2" to_aid="1"><movement mid="0">
						<from-point>2</from-point><to-point>1</to-point><min-duration>0.5</min-duration><max-duration>5</max-duration>
						<energy-function><monomial degree="-1" coeff="60" /><monomial degree="1" coeff="70" /></energy-function>
					</movement></movements></dynamic-activity>
					<dynamic-activity aid="14"><movements from_aid="1" to_aid="0"><movement mid="0">
						<from-point>1</from-point><to-point>0</to-point><min-duration>0.5</min-duration><max-duration>5</max-duration>
						<energy-function><monomial degree="-1" coeff="120" /><monomial degree="1" coeff="55" /></energy-function>
					</movement></movements></dynamic-activity>
					<dynamic-activity aid="15"><movements from_aid="2" to_aid="0"><movement mid="0">
						<from-point>2</from-point><to-point>0</to-point><min-duration>0.5</min-duration><max-duration>5</max-duration>
						<energy-function><monomial degree="-1" coeff="110" /><monomial degree="1" coeff="65" /></energy-function>
					</movement></movements></dynamic-activity>
				</activities>
				<power-saving-modes>
					<power-mode pid="0"><minimal-idle-time>0</minimal-idle-time><expected-input-power>100</expected-input-power></power-mode>
				</power-saving-modes>
			</robot>
		</robots>
		<production-cycle-time>8</production-cycle-time>
	</instance>
</dataset>
