<?xml version="1.0" encoding="UTF-8"?>
<dataset xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="dataset.xsd">
    <name>Instances with 3 robots</name>
    <instance>
        <name>Robotic line 0</name>
        <robots>
            <robot>
                <name>Robot 0</name>
                <activities>
                    <static-activity aid="0">
                        <min-duration>1.537348</min-duration>
                        <max-duration>28.385865</max-duration>
                        <locations>
                            <location lid="0">
                                <point>0</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="52.939706" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="1">
                        <min-duration>1.957395</min-duration>
                        <max-duration>9.285864</max-duration>
                        <locations>
                            <location lid="0">
                                <point>1</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="64.239685" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="2">
                        <min-duration>0.868386</min-duration>
                        <max-duration>25.909930</max-duration>
                        <locations>
                            <location lid="0">
                                <point>2</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="68.129333" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>3</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="78.613029" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>4</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="77.082460" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="4">
                        <min-duration>0.345555</min-duration>
                        <max-duration>21.071409</max-duration>
                        <locations>
                            <location lid="0">
                                <point>5</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="61.611732" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>6</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="54.712257" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="5">
                        <min-duration>0.131115</min-duration>
                        <max-duration>28.263953</max-duration>
                        <locations>
                            <location lid="0">
                                <point>7</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="59.162564" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>8</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="69.120342" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>9</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="52.971064" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="9">
                        <min-duration>1.913082</min-duration>
                        <max-duration>38.325357</max-duration>
                        <locations>
                            <location lid="0">
                                <point>10</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="62.326964" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>11</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="70.410753" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="10">
                        <min-duration>2.143897</min-duration>
                        <max-duration>40.069239</max-duration>
                        <locations>
                            <location lid="0">
                                <point>12</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="73.707309" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="12">
                        <min-duration>0.733399</min-duration>
                        <max-duration>17.635983</max-duration>
                        <locations>
                            <location lid="0">
                                <point>13</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="86.113013" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="14">
                        <min-duration>3.188753</min-duration>
                        <max-duration>13.471785</max-duration>
                        <locations>
                            <location lid="0">
                                <point>14</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="67.051707" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>15</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="91.742070" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>16</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="80.567483" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="16">
                        <min-duration>3.169569</min-duration>
                        <max-duration>31.905300</max-duration>
                        <locations>
                            <location lid="0">
                                <point>17</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="96.012304" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="17">
                        <min-duration>3.458966</min-duration>
                        <max-duration>28.518623</max-duration>
                        <locations>
                            <location lid="0">
                                <point>18</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="54.499777" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>19</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="54.463247" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="19">
                        <min-duration>3.864535</min-duration>
                        <max-duration>9.972659</max-duration>
                        <locations>
                            <location lid="0">
                                <point>20</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="69.974985" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>21</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="98.912341" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="21">
                        <min-duration>4.652153</min-duration>
                        <max-duration>44.220118</max-duration>
                        <locations>
                            <location lid="0">
                                <point>22</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="74.892967" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>23</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="69.108599" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="23">
                        <min-duration>0.997833</min-duration>
                        <max-duration>21.991111</max-duration>
                        <locations>
                            <location lid="0">
                                <point>24</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="90.467182" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>25</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="96.613108" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>26</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="89.494807" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="24">
                        <min-duration>3.046186</min-duration>
                        <max-duration>33.980322</max-duration>
                        <locations>
                            <location lid="0">
                                <point>27</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="83.769879" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>28</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="84.003808" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>29</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="69.140732" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="41" last_in_cycle="true">
                        <min-duration>1.742460</min-duration>
                        <max-duration>35.864282</max-duration>
                        <locations>
                            <location lid="0">
                                <point>30</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="50.911986" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <dynamic-activity aid="3">
                        <movements from_aid="1" to_aid="2">
                            <movement mid="0">
                                <from-point>1</from-point>
                                <to-point>3</to-point>
                                <min-duration>1.630680</min-duration>
                                <max-duration>1.641618</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="333.036904"/>
                                    <monomial degree="0" coeff="58.270483"/>
                                    <monomial degree="1" coeff="84.725311"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>1</from-point>
                                <to-point>4</to-point>
                                <min-duration>0.884147</min-duration>
                                <max-duration>12.700971</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="327.660749"/>
                                    <monomial degree="0" coeff="51.685234"/>
                                    <monomial degree="1" coeff="63.838274"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>1</from-point>
                                <to-point>2</to-point>
                                <min-duration>0.948231</min-duration>
                                <max-duration>11.261040</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="273.203832"/>
                                    <monomial degree="0" coeff="34.641590"/>
                                    <monomial degree="1" coeff="70.786449"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="6">
                        <movements from_aid="4" to_aid="5">
                            <movement mid="0">
                                <from-point>6</from-point>
                                <to-point>9</to-point>
                                <min-duration>1.963690</min-duration>
                                <max-duration>6.325341</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="265.514260"/>
                                    <monomial degree="0" coeff="35.108885"/>
                                    <monomial degree="1" coeff="73.432071"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>6</from-point>
                                <to-point>7</to-point>
                                <min-duration>1.483206</min-duration>
                                <max-duration>8.270188</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="252.597911"/>
                                    <monomial degree="0" coeff="11.165188"/>
                                    <monomial degree="1" coeff="67.753028"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>5</from-point>
                                <to-point>9</to-point>
                                <min-duration>1.589059</min-duration>
                                <max-duration>5.935223</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="303.829185"/>
                                    <monomial degree="0" coeff="17.180379"/>
                                    <monomial degree="1" coeff="61.374678"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>5</from-point>
                                <to-point>8</to-point>
                                <min-duration>1.554219</min-duration>
                                <max-duration>8.561548</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="261.375389"/>
                                    <monomial degree="0" coeff="8.716692"/>
                                    <monomial degree="1" coeff="63.617956"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="7">
                        <movements from_aid="2" to_aid="4">
                            <movement mid="0">
                                <from-point>3</from-point>
                                <to-point>5</to-point>
                                <min-duration>0.575447</min-duration>
                                <max-duration>8.586754</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="311.335254"/>
                                    <monomial degree="0" coeff="52.193998"/>
                                    <monomial degree="1" coeff="68.228501"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>2</from-point>
                                <to-point>5</to-point>
                                <min-duration>0.550114</min-duration>
                                <max-duration>11.475072</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="349.663256"/>
                                    <monomial degree="0" coeff="22.826285"/>
                                    <monomial degree="1" coeff="65.814837"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>3</from-point>
                                <to-point>6</to-point>
                                <min-duration>0.711082</min-duration>
                                <max-duration>11.968658</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="286.791757"/>
                                    <monomial degree="0" coeff="11.683718"/>
                                    <monomial degree="1" coeff="65.739172"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>2</from-point>
                                <to-point>6</to-point>
                                <min-duration>1.365041</min-duration>
                                <max-duration>6.683958</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="278.990872"/>
                                    <monomial degree="0" coeff="8.532100"/>
                                    <monomial degree="1" coeff="75.034796"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>4</from-point>
                                <to-point>5</to-point>
                                <min-duration>0.671038</min-duration>
                                <max-duration>7.408227</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="349.722432"/>
                                    <monomial degree="0" coeff="40.850754"/>
                                    <monomial degree="1" coeff="75.242272"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="8">
                        <movements from_aid="5" to_aid="1">
                            <movement mid="0">
                                <from-point>8</from-point>
                                <to-point>1</to-point>
                                <min-duration>1.202412</min-duration>
                                <max-duration>7.889159</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="338.443799"/>
                                    <monomial degree="0" coeff="13.537225"/>
                                    <monomial degree="1" coeff="81.862066"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>7</from-point>
                                <to-point>1</to-point>
                                <min-duration>0.866589</min-duration>
                                <max-duration>12.116009</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="259.766041"/>
                                    <monomial degree="0" coeff="47.150189"/>
                                    <monomial degree="1" coeff="72.902006"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>9</from-point>
                                <to-point>1</to-point>
                                <min-duration>0.801934</min-duration>
                                <max-duration>1.957658</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="311.429192"/>
                                    <monomial degree="0" coeff="10.887537"/>
                                    <monomial degree="1" coeff="77.472984"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="11">
                        <movements from_aid="9" to_aid="10">
                            <movement mid="0">
                                <from-point>10</from-point>
                                <to-point>12</to-point>
                                <min-duration>1.467769</min-duration>
                                <max-duration>5.748713</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="300.549041"/>
                                    <monomial degree="0" coeff="37.056024"/>
                                    <monomial degree="1" coeff="76.753157"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>11</from-point>
                                <to-point>12</to-point>
                                <min-duration>0.971709</min-duration>
                                <max-duration>11.011948</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="320.381764"/>
                                    <monomial degree="0" coeff="8.408481"/>
                                    <monomial degree="1" coeff="73.155365"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="13">
                        <movements from_aid="10" to_aid="12">
                            <movement mid="0">
                                <from-point>12</from-point>
                                <to-point>13</to-point>
                                <min-duration>1.477571</min-duration>
                                <max-duration>2.311226</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="251.638800"/>
                                    <monomial degree="0" coeff="10.134794"/>
                                    <monomial degree="1" coeff="70.399443"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="15">
                        <movements from_aid="12" to_aid="14">
                            <movement mid="0">
                                <from-point>13</from-point>
                                <to-point>14</to-point>
                                <min-duration>1.591574</min-duration>
                                <max-duration>8.066083</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="264.480782"/>
                                    <monomial degree="0" coeff="18.019663"/>
                                    <monomial degree="1" coeff="71.438857"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>13</from-point>
                                <to-point>15</to-point>
                                <min-duration>0.580516</min-duration>
                                <max-duration>10.866387</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="330.752734"/>
                                    <monomial degree="0" coeff="12.575534"/>
                                    <monomial degree="1" coeff="81.880804"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>13</from-point>
                                <to-point>16</to-point>
                                <min-duration>1.993855</min-duration>
                                <max-duration>9.142149</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="285.936177"/>
                                    <monomial degree="0" coeff="21.162442"/>
                                    <monomial degree="1" coeff="70.545703"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="18">
                        <movements from_aid="16" to_aid="17">
                            <movement mid="0">
                                <from-point>17</from-point>
                                <to-point>19</to-point>
                                <min-duration>0.689106</min-duration>
                                <max-duration>11.733678</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="326.434359"/>
                                    <monomial degree="0" coeff="55.855275"/>
                                    <monomial degree="1" coeff="61.859426"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>17</from-point>
                                <to-point>18</to-point>
                                <min-duration>1.105554</min-duration>
                                <max-duration>1.833085</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="325.769928"/>
                                    <monomial degree="0" coeff="30.188794"/>
                                    <monomial degree="1" coeff="73.099245"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="20">
                        <movements from_aid="17" to_aid="19">
                            <movement mid="0">
                                <from-point>18</from-point>
                                <to-point>21</to-point>
                                <min-duration>0.715929</min-duration>
                                <max-duration>8.137106</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="329.920140"/>
                                    <monomial degree="0" coeff="14.063657"/>
                                    <monomial degree="1" coeff="61.836616"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>19</from-point>
                                <to-point>21</to-point>
                                <min-duration>0.735516</min-duration>
                                <max-duration>8.580332</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="312.466104"/>
                                    <monomial degree="0" coeff="6.904759"/>
                                    <monomial degree="1" coeff="67.714425"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>19</from-point>
                                <to-point>20</to-point>
                                <min-duration>0.534223</min-duration>
                                <max-duration>0.608404</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="336.044850"/>
                                    <monomial degree="0" coeff="26.539719"/>
                                    <monomial degree="1" coeff="76.115719"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="22">
                        <movements from_aid="19" to_aid="21">
                            <movement mid="0">
                                <from-point>21</from-point>
                                <to-point>23</to-point>
                                <min-duration>1.144129</min-duration>
                                <max-duration>4.255823</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="331.592005"/>
                                    <monomial degree="0" coeff="40.694447"/>
                                    <monomial degree="1" coeff="73.924112"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>20</from-point>
                                <to-point>22</to-point>
                                <min-duration>1.319081</min-duration>
                                <max-duration>2.808978</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="305.740380"/>
                                    <monomial degree="0" coeff="57.090804"/>
                                    <monomial degree="1" coeff="69.514258"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="25">
                        <movements from_aid="23" to_aid="24">
                            <movement mid="0">
                                <from-point>26</from-point>
                                <to-point>28</to-point>
                                <min-duration>1.885639</min-duration>
                                <max-duration>3.165277</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="326.540952"/>
                                    <monomial degree="0" coeff="49.214895"/>
                                    <monomial degree="1" coeff="78.633944"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>24</from-point>
                                <to-point>29</to-point>
                                <min-duration>0.678139</min-duration>
                                <max-duration>2.231205</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="337.808159"/>
                                    <monomial degree="0" coeff="44.627546"/>
                                    <monomial degree="1" coeff="63.982345"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>25</from-point>
                                <to-point>29</to-point>
                                <min-duration>0.946194</min-duration>
                                <max-duration>10.100173</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="328.668675"/>
                                    <monomial degree="0" coeff="20.191060"/>
                                    <monomial degree="1" coeff="68.923002"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>25</from-point>
                                <to-point>27</to-point>
                                <min-duration>1.938522</min-duration>
                                <max-duration>12.544032</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="346.055075"/>
                                    <monomial degree="0" coeff="50.635429"/>
                                    <monomial degree="1" coeff="68.853548"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="26">
                        <movements from_aid="14" to_aid="16">
                            <movement mid="0">
                                <from-point>15</from-point>
                                <to-point>17</to-point>
                                <min-duration>0.715974</min-duration>
                                <max-duration>10.212124</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="268.282234"/>
                                    <monomial degree="0" coeff="49.362456"/>
                                    <monomial degree="1" coeff="76.394987"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>14</from-point>
                                <to-point>17</to-point>
                                <min-duration>1.583828</min-duration>
                                <max-duration>12.364646</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="303.445012"/>
                                    <monomial degree="0" coeff="41.651613"/>
                                    <monomial degree="1" coeff="75.420295"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>16</from-point>
                                <to-point>17</to-point>
                                <min-duration>0.544593</min-duration>
                                <max-duration>4.970375</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="261.821147"/>
                                    <monomial degree="0" coeff="3.963974"/>
                                    <monomial degree="1" coeff="70.877923"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="27">
                        <movements from_aid="14" to_aid="23">
                            <movement mid="0">
                                <from-point>16</from-point>
                                <to-point>25</to-point>
                                <min-duration>0.557455</min-duration>
                                <max-duration>10.166122</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="346.584775"/>
                                    <monomial degree="0" coeff="59.449676"/>
                                    <monomial degree="1" coeff="61.228752"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>15</from-point>
                                <to-point>24</to-point>
                                <min-duration>1.411511</min-duration>
                                <max-duration>13.048303</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="268.041697"/>
                                    <monomial degree="0" coeff="10.036848"/>
                                    <monomial degree="1" coeff="63.781242"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>15</from-point>
                                <to-point>25</to-point>
                                <min-duration>1.038994</min-duration>
                                <max-duration>4.358272</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="348.862515"/>
                                    <monomial degree="0" coeff="32.446486"/>
                                    <monomial degree="1" coeff="74.682872"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>14</from-point>
                                <to-point>24</to-point>
                                <min-duration>1.788885</min-duration>
                                <max-duration>6.998453</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="344.136277"/>
                                    <monomial degree="0" coeff="44.460262"/>
                                    <monomial degree="1" coeff="67.605483"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>16</from-point>
                                <to-point>24</to-point>
                                <min-duration>1.460963</min-duration>
                                <max-duration>1.596375</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="337.619824"/>
                                    <monomial degree="0" coeff="22.131397"/>
                                    <monomial degree="1" coeff="69.438341"/>
                                </energy-function>
                            </movement>
                            <movement mid="5">
                                <from-point>15</from-point>
                                <to-point>26</to-point>
                                <min-duration>1.812579</min-duration>
                                <max-duration>3.482122</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="277.922674"/>
                                    <monomial degree="0" coeff="26.460764"/>
                                    <monomial degree="1" coeff="74.054983"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="28">
                        <movements from_aid="21" to_aid="9">
                            <movement mid="0">
                                <from-point>22</from-point>
                                <to-point>10</to-point>
                                <min-duration>1.356399</min-duration>
                                <max-duration>5.104542</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="314.287054"/>
                                    <monomial degree="0" coeff="9.133094"/>
                                    <monomial degree="1" coeff="67.563554"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>23</from-point>
                                <to-point>10</to-point>
                                <min-duration>1.743577</min-duration>
                                <max-duration>9.914888</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="346.067804"/>
                                    <monomial degree="0" coeff="37.144636"/>
                                    <monomial degree="1" coeff="74.456353"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>22</from-point>
                                <to-point>11</to-point>
                                <min-duration>1.906140</min-duration>
                                <max-duration>8.702840</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="313.730154"/>
                                    <monomial degree="0" coeff="17.042503"/>
                                    <monomial degree="1" coeff="68.778126"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="29">
                        <movements from_aid="21" to_aid="23">
                            <movement mid="0">
                                <from-point>23</from-point>
                                <to-point>25</to-point>
                                <min-duration>0.721217</min-duration>
                                <max-duration>5.416420</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="345.372682"/>
                                    <monomial degree="0" coeff="0.169056"/>
                                    <monomial degree="1" coeff="84.539963"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>23</from-point>
                                <to-point>26</to-point>
                                <min-duration>0.872281</min-duration>
                                <max-duration>2.590011</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="301.083230"/>
                                    <monomial degree="0" coeff="11.467297"/>
                                    <monomial degree="1" coeff="69.142575"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>22</from-point>
                                <to-point>26</to-point>
                                <min-duration>1.470817</min-duration>
                                <max-duration>5.441920</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="340.029352"/>
                                    <monomial degree="0" coeff="32.256871"/>
                                    <monomial degree="1" coeff="82.934013"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>22</from-point>
                                <to-point>24</to-point>
                                <min-duration>1.574223</min-duration>
                                <max-duration>3.386867</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="316.207631"/>
                                    <monomial degree="0" coeff="6.288806"/>
                                    <monomial degree="1" coeff="77.430034"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="30">
                        <movements from_aid="24" to_aid="9">
                            <movement mid="0">
                                <from-point>29</from-point>
                                <to-point>11</to-point>
                                <min-duration>1.016009</min-duration>
                                <max-duration>9.998636</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="331.457798"/>
                                    <monomial degree="0" coeff="29.155892"/>
                                    <monomial degree="1" coeff="84.545070"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>28</from-point>
                                <to-point>10</to-point>
                                <min-duration>1.064942</min-duration>
                                <max-duration>3.964939</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="324.564989"/>
                                    <monomial degree="0" coeff="14.638927"/>
                                    <monomial degree="1" coeff="69.499681"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>29</from-point>
                                <to-point>10</to-point>
                                <min-duration>1.611090</min-duration>
                                <max-duration>7.118412</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="281.080598"/>
                                    <monomial degree="0" coeff="35.138389"/>
                                    <monomial degree="1" coeff="68.423935"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>27</from-point>
                                <to-point>10</to-point>
                                <min-duration>1.784570</min-duration>
                                <max-duration>13.340538</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="280.515658"/>
                                    <monomial degree="0" coeff="55.746819"/>
                                    <monomial degree="1" coeff="77.209073"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="31">
                        <movements from_aid="24" to_aid="16">
                            <movement mid="0">
                                <from-point>29</from-point>
                                <to-point>17</to-point>
                                <min-duration>0.936709</min-duration>
                                <max-duration>9.333827</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="311.968346"/>
                                    <monomial degree="0" coeff="3.052585"/>
                                    <monomial degree="1" coeff="78.856538"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>27</from-point>
                                <to-point>17</to-point>
                                <min-duration>1.913322</min-duration>
                                <max-duration>2.816179</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="269.396219"/>
                                    <monomial degree="0" coeff="4.767447"/>
                                    <monomial degree="1" coeff="84.653969"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>28</from-point>
                                <to-point>17</to-point>
                                <min-duration>0.522678</min-duration>
                                <max-duration>12.409634</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="264.968633"/>
                                    <monomial degree="0" coeff="53.036594"/>
                                    <monomial degree="1" coeff="68.103856"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="32">
                        <movements from_aid="0" to_aid="9">
                            <movement mid="0">
                                <from-point>0</from-point>
                                <to-point>11</to-point>
                                <min-duration>1.227949</min-duration>
                                <max-duration>5.967384</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="263.193396"/>
                                    <monomial degree="0" coeff="59.652389"/>
                                    <monomial degree="1" coeff="71.258646"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>0</from-point>
                                <to-point>10</to-point>
                                <min-duration>1.707164</min-duration>
                                <max-duration>5.891896</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="262.918885"/>
                                    <monomial degree="0" coeff="25.251164"/>
                                    <monomial degree="1" coeff="71.968644"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="33">
                        <movements from_aid="0" to_aid="16">
                            <movement mid="0">
                                <from-point>0</from-point>
                                <to-point>17</to-point>
                                <min-duration>1.356323</min-duration>
                                <max-duration>6.881403</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="262.402862"/>
                                    <monomial degree="0" coeff="14.262249"/>
                                    <monomial degree="1" coeff="82.849622"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="34">
                        <movements from_aid="0" to_aid="23">
                            <movement mid="0">
                                <from-point>0</from-point>
                                <to-point>25</to-point>
                                <min-duration>1.985997</min-duration>
                                <max-duration>6.611088</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="253.588576"/>
                                    <monomial degree="0" coeff="45.601548"/>
                                    <monomial degree="1" coeff="82.930235"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>0</from-point>
                                <to-point>26</to-point>
                                <min-duration>1.206323</min-duration>
                                <max-duration>7.551709</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="254.290851"/>
                                    <monomial degree="0" coeff="22.186259"/>
                                    <monomial degree="1" coeff="83.150731"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>0</from-point>
                                <to-point>24</to-point>
                                <min-duration>1.407345</min-duration>
                                <max-duration>9.156092</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="310.635164"/>
                                    <monomial degree="0" coeff="56.036338"/>
                                    <monomial degree="1" coeff="69.876524"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="35">
                        <movements from_aid="14" to_aid="1">
                            <movement mid="0">
                                <from-point>14</from-point>
                                <to-point>1</to-point>
                                <min-duration>1.817052</min-duration>
                                <max-duration>11.017659</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="296.836214"/>
                                    <monomial degree="0" coeff="7.739548"/>
                                    <monomial degree="1" coeff="84.736478"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>15</from-point>
                                <to-point>1</to-point>
                                <min-duration>1.937915</min-duration>
                                <max-duration>12.896698</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="334.337841"/>
                                    <monomial degree="0" coeff="5.341409"/>
                                    <monomial degree="1" coeff="79.277798"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>16</from-point>
                                <to-point>1</to-point>
                                <min-duration>1.726718</min-duration>
                                <max-duration>12.699752</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="293.459373"/>
                                    <monomial degree="0" coeff="0.515734"/>
                                    <monomial degree="1" coeff="69.497549"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="36">
                        <movements from_aid="14" to_aid="4">
                            <movement mid="0">
                                <from-point>14</from-point>
                                <to-point>6</to-point>
                                <min-duration>1.558703</min-duration>
                                <max-duration>9.221413</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="336.232882"/>
                                    <monomial degree="0" coeff="55.668611"/>
                                    <monomial degree="1" coeff="62.755713"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>16</from-point>
                                <to-point>6</to-point>
                                <min-duration>0.951541</min-duration>
                                <max-duration>1.638165</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="288.116128"/>
                                    <monomial degree="0" coeff="47.021756"/>
                                    <monomial degree="1" coeff="72.000148"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>15</from-point>
                                <to-point>5</to-point>
                                <min-duration>1.724320</min-duration>
                                <max-duration>5.199978</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="310.492691"/>
                                    <monomial degree="0" coeff="56.562316"/>
                                    <monomial degree="1" coeff="60.009525"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="37">
                        <movements from_aid="21" to_aid="1">
                            <movement mid="0">
                                <from-point>23</from-point>
                                <to-point>1</to-point>
                                <min-duration>0.747130</min-duration>
                                <max-duration>6.421108</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="258.110210"/>
                                    <monomial degree="0" coeff="18.099940"/>
                                    <monomial degree="1" coeff="84.683854"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>22</from-point>
                                <to-point>1</to-point>
                                <min-duration>1.430484</min-duration>
                                <max-duration>9.186496</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="270.478660"/>
                                    <monomial degree="0" coeff="16.250335"/>
                                    <monomial degree="1" coeff="71.536268"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="38">
                        <movements from_aid="21" to_aid="4">
                            <movement mid="0">
                                <from-point>22</from-point>
                                <to-point>5</to-point>
                                <min-duration>0.948561</min-duration>
                                <max-duration>11.063684</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="317.413944"/>
                                    <monomial degree="0" coeff="29.461299"/>
                                    <monomial degree="1" coeff="76.293211"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>23</from-point>
                                <to-point>6</to-point>
                                <min-duration>1.174513</min-duration>
                                <max-duration>12.812924</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="273.385448"/>
                                    <monomial degree="0" coeff="12.476253"/>
                                    <monomial degree="1" coeff="74.451993"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="39">
                        <movements from_aid="24" to_aid="1">
                            <movement mid="0">
                                <from-point>27</from-point>
                                <to-point>1</to-point>
                                <min-duration>1.235418</min-duration>
                                <max-duration>9.904084</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="257.342096"/>
                                    <monomial degree="0" coeff="38.964435"/>
                                    <monomial degree="1" coeff="68.851499"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>29</from-point>
                                <to-point>1</to-point>
                                <min-duration>1.722598</min-duration>
                                <max-duration>4.685489</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="274.555197"/>
                                    <monomial degree="0" coeff="43.696943"/>
                                    <monomial degree="1" coeff="61.826753"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>28</from-point>
                                <to-point>1</to-point>
                                <min-duration>1.884370</min-duration>
                                <max-duration>5.929158</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="320.906503"/>
                                    <monomial degree="0" coeff="16.587950"/>
                                    <monomial degree="1" coeff="64.628016"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="40">
                        <movements from_aid="24" to_aid="4">
                            <movement mid="0">
                                <from-point>28</from-point>
                                <to-point>6</to-point>
                                <min-duration>1.024812</min-duration>
                                <max-duration>7.137381</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="280.322083"/>
                                    <monomial degree="0" coeff="25.382279"/>
                                    <monomial degree="1" coeff="81.985155"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>27</from-point>
                                <to-point>5</to-point>
                                <min-duration>1.176984</min-duration>
                                <max-duration>12.109758</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="328.848355"/>
                                    <monomial degree="0" coeff="7.504942"/>
                                    <monomial degree="1" coeff="73.635225"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>28</from-point>
                                <to-point>5</to-point>
                                <min-duration>1.013999</min-duration>
                                <max-duration>7.352970</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="292.597776"/>
                                    <monomial degree="0" coeff="13.276238"/>
                                    <monomial degree="1" coeff="61.445461"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>29</from-point>
                                <to-point>5</to-point>
                                <min-duration>1.053847</min-duration>
                                <max-duration>4.790763</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="328.113930"/>
                                    <monomial degree="0" coeff="33.799654"/>
                                    <monomial degree="1" coeff="74.205223"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="42">
                        <movements from_aid="2" to_aid="41">
                            <movement mid="0">
                                <from-point>2</from-point>
                                <to-point>30</to-point>
                                <min-duration>1.577489</min-duration>
                                <max-duration>7.646557</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="306.396777"/>
                                    <monomial degree="0" coeff="11.497976"/>
                                    <monomial degree="1" coeff="63.599122"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>3</from-point>
                                <to-point>30</to-point>
                                <min-duration>1.080533</min-duration>
                                <max-duration>4.823839</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="262.789210"/>
                                    <monomial degree="0" coeff="13.380600"/>
                                    <monomial degree="1" coeff="80.428065"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>4</from-point>
                                <to-point>30</to-point>
                                <min-duration>0.607326</min-duration>
                                <max-duration>4.620700</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="325.552188"/>
                                    <monomial degree="0" coeff="5.560186"/>
                                    <monomial degree="1" coeff="70.051352"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="43">
                        <movements from_aid="5" to_aid="41">
                            <movement mid="0">
                                <from-point>8</from-point>
                                <to-point>30</to-point>
                                <min-duration>1.257656</min-duration>
                                <max-duration>10.842124</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="265.900343"/>
                                    <monomial degree="0" coeff="23.010898"/>
                                    <monomial degree="1" coeff="75.961755"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>9</from-point>
                                <to-point>30</to-point>
                                <min-duration>1.865323</min-duration>
                                <max-duration>8.187589</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="336.288460"/>
                                    <monomial degree="0" coeff="48.152770"/>
                                    <monomial degree="1" coeff="67.649617"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>7</from-point>
                                <to-point>30</to-point>
                                <min-duration>0.929294</min-duration>
                                <max-duration>8.238723</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="310.956829"/>
                                    <monomial degree="0" coeff="2.354800"/>
                                    <monomial degree="1" coeff="78.648728"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="44">
                        <movements from_aid="41" to_aid="0">
                            <movement mid="0">
                                <from-point>30</from-point>
                                <to-point>0</to-point>
                                <min-duration>0.866550</min-duration>
                                <max-duration>5.645011</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="312.277929"/>
                                    <monomial degree="0" coeff="1.161686"/>
                                    <monomial degree="1" coeff="60.879286"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                </activities>
                <power-saving-modes>
                    <power-mode pid="0">
                        <name>power mode 0</name>
                        <minimal-idle-time>0.000000</minimal-idle-time>
                    </power-mode>
                </power-saving-modes>
            </robot>
            <robot>
                <name>Robot 1</name>
                <activities>
                    <static-activity aid="45">
                        <min-duration>1.128832</min-duration>
                        <max-duration>40.034015</max-duration>
                        <locations>
                            <location lid="0">
                                <point>31</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="89.787951" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>32</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="72.467988" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>33</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="99.421343" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="46">
                        <min-duration>4.410606</min-duration>
                        <max-duration>37.202286</max-duration>
                        <locations>
                            <location lid="0">
                                <point>34</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="98.915680" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="48">
                        <min-duration>2.009477</min-duration>
                        <max-duration>24.684705</max-duration>
                        <locations>
                            <location lid="0">
                                <point>35</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="87.781493" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>36</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="70.786571" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="50" last_in_cycle="true">
                        <min-duration>2.476926</min-duration>
                        <max-duration>24.014606</max-duration>
                        <locations>
                            <location lid="0">
                                <point>37</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="91.172427" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>38</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="62.177293" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <dynamic-activity aid="47">
                        <movements from_aid="45" to_aid="46">
                            <movement mid="0">
                                <from-point>31</from-point>
                                <to-point>34</to-point>
                                <min-duration>1.524374</min-duration>
                                <max-duration>11.686950</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="260.345856"/>
                                    <monomial degree="0" coeff="31.865763"/>
                                    <monomial degree="1" coeff="76.401675"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>32</from-point>
                                <to-point>34</to-point>
                                <min-duration>0.730014</min-duration>
                                <max-duration>9.221797</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="269.183248"/>
                                    <monomial degree="0" coeff="27.231864"/>
                                    <monomial degree="1" coeff="65.606333"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>33</from-point>
                                <to-point>34</to-point>
                                <min-duration>0.896824</min-duration>
                                <max-duration>11.440445</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="345.339277"/>
                                    <monomial degree="0" coeff="4.922904"/>
                                    <monomial degree="1" coeff="81.080248"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="49">
                        <movements from_aid="46" to_aid="48">
                            <movement mid="0">
                                <from-point>34</from-point>
                                <to-point>36</to-point>
                                <min-duration>1.956526</min-duration>
                                <max-duration>12.091631</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="345.015364"/>
                                    <monomial degree="0" coeff="57.785095"/>
                                    <monomial degree="1" coeff="60.923879"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>34</from-point>
                                <to-point>35</to-point>
                                <min-duration>0.776492</min-duration>
                                <max-duration>1.202186</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="255.938661"/>
                                    <monomial degree="0" coeff="17.165644"/>
                                    <monomial degree="1" coeff="81.042008"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="51">
                        <movements from_aid="48" to_aid="50">
                            <movement mid="0">
                                <from-point>35</from-point>
                                <to-point>38</to-point>
                                <min-duration>0.912209</min-duration>
                                <max-duration>7.239705</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="266.117138"/>
                                    <monomial degree="0" coeff="23.583142"/>
                                    <monomial degree="1" coeff="60.871417"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>35</from-point>
                                <to-point>37</to-point>
                                <min-duration>1.143412</min-duration>
                                <max-duration>2.474449</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="278.062781"/>
                                    <monomial degree="0" coeff="12.480249"/>
                                    <monomial degree="1" coeff="64.794386"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>36</from-point>
                                <to-point>38</to-point>
                                <min-duration>1.006839</min-duration>
                                <max-duration>7.011554</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="270.214235"/>
                                    <monomial degree="0" coeff="18.512888"/>
                                    <monomial degree="1" coeff="83.575645"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="52">
                        <movements from_aid="50" to_aid="45">
                            <movement mid="0">
                                <from-point>37</from-point>
                                <to-point>32</to-point>
                                <min-duration>0.798407</min-duration>
                                <max-duration>11.761807</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="305.873074"/>
                                    <monomial degree="0" coeff="57.296084"/>
                                    <monomial degree="1" coeff="74.458633"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>38</from-point>
                                <to-point>31</to-point>
                                <min-duration>1.067985</min-duration>
                                <max-duration>12.695643</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="325.118865"/>
                                    <monomial degree="0" coeff="36.076857"/>
                                    <monomial degree="1" coeff="73.667145"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>37</from-point>
                                <to-point>31</to-point>
                                <min-duration>0.560177</min-duration>
                                <max-duration>2.024426</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="284.127692"/>
                                    <monomial degree="0" coeff="55.749123"/>
                                    <monomial degree="1" coeff="69.974445"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>37</from-point>
                                <to-point>33</to-point>
                                <min-duration>1.924825</min-duration>
                                <max-duration>3.952714</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="324.614827"/>
                                    <monomial degree="0" coeff="21.058144"/>
                                    <monomial degree="1" coeff="70.889477"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                </activities>
                <power-saving-modes>
                    <power-mode pid="0">
                        <name>power mode 0</name>
                        <minimal-idle-time>0.000000</minimal-idle-time>
                    </power-mode>
                </power-saving-modes>
            </robot>
            <robot>
                <name>Robot 2</name>
                <activities>
                    <static-activity aid="53">
                        <min-duration>4.394498</min-duration>
                        <max-duration>37.625873</max-duration>
                        <locations>
                            <location lid="0">
                                <point>39</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="80.545712" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>40</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="77.257687" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>41</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="96.473217" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="54">
                        <min-duration>0.036934</min-duration>
                        <max-duration>39.399066</max-duration>
                        <locations>
                            <location lid="0">
                                <point>42</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="59.718108" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>43</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="95.553137" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>44</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="56.671042" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="56">
                        <min-duration>4.497556</min-duration>
                        <max-duration>16.397422</max-duration>
                        <locations>
                            <location lid="0">
                                <point>45</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="97.543890" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="57">
                        <min-duration>1.094777</min-duration>
                        <max-duration>12.223223</max-duration>
                        <locations>
                            <location lid="0">
                                <point>46</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="87.035345" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>47</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="78.527005" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>48</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="78.020938" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="61">
                        <min-duration>3.082527</min-duration>
                        <max-duration>19.258555</max-duration>
                        <locations>
                            <location lid="0">
                                <point>49</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="70.072157" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>50</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="82.352678" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>51</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="63.078963" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="62">
                        <min-duration>0.672041</min-duration>
                        <max-duration>37.810627</max-duration>
                        <locations>
                            <location lid="0">
                                <point>52</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="95.447187" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>53</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="95.116211" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>54</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="91.819951" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="63">
                        <min-duration>1.326759</min-duration>
                        <max-duration>22.172337</max-duration>
                        <locations>
                            <location lid="0">
                                <point>55</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="91.314206" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>56</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="84.496768" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>57</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="86.499551" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="64">
                        <min-duration>3.403339</min-duration>
                        <max-duration>20.334338</max-duration>
                        <locations>
                            <location lid="0">
                                <point>58</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="54.260778" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>59</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="87.235679" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="2">
                                <point>60</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="58.053018" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <static-activity aid="74" last_in_cycle="true">
                        <min-duration>1.375348</min-duration>
                        <max-duration>5.080145</max-duration>
                        <locations>
                            <location lid="0">
                                <point>61</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="83.153989" />
                                </location-dependent-power-consumption>
                            </location>
                            <location lid="1">
                                <point>62</point>
                                <location-dependent-power-consumption>
                                    <consumption pid="0" input_power="58.646392" />
                                </location-dependent-power-consumption>
                            </location>
                        </locations>
                    </static-activity>
                    <dynamic-activity aid="55">
                        <movements from_aid="53" to_aid="54">
                            <movement mid="0">
                                <from-point>39</from-point>
                                <to-point>44</to-point>
                                <min-duration>0.657567</min-duration>
                                <max-duration>3.263715</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="307.856345"/>
                                    <monomial degree="0" coeff="18.468867"/>
                                    <monomial degree="1" coeff="67.311803"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>39</from-point>
                                <to-point>42</to-point>
                                <min-duration>1.900546</min-duration>
                                <max-duration>4.406334</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="341.133244"/>
                                    <monomial degree="0" coeff="47.696655"/>
                                    <monomial degree="1" coeff="77.594356"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>41</from-point>
                                <to-point>42</to-point>
                                <min-duration>1.451669</min-duration>
                                <max-duration>3.924487</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="267.988128"/>
                                    <monomial degree="0" coeff="7.270202"/>
                                    <monomial degree="1" coeff="74.710949"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>40</from-point>
                                <to-point>42</to-point>
                                <min-duration>1.621158</min-duration>
                                <max-duration>12.663674</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="327.907143"/>
                                    <monomial degree="0" coeff="53.575461"/>
                                    <monomial degree="1" coeff="75.663066"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>41</from-point>
                                <to-point>44</to-point>
                                <min-duration>1.909923</min-duration>
                                <max-duration>9.323182</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="266.869288"/>
                                    <monomial degree="0" coeff="12.508634"/>
                                    <monomial degree="1" coeff="74.018095"/>
                                </energy-function>
                            </movement>
                            <movement mid="5">
                                <from-point>40</from-point>
                                <to-point>44</to-point>
                                <min-duration>1.841403</min-duration>
                                <max-duration>9.967706</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="284.373284"/>
                                    <monomial degree="0" coeff="16.473442"/>
                                    <monomial degree="1" coeff="67.316204"/>
                                </energy-function>
                            </movement>
                            <movement mid="6">
                                <from-point>40</from-point>
                                <to-point>43</to-point>
                                <min-duration>1.656050</min-duration>
                                <max-duration>12.618425</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="257.521341"/>
                                    <monomial degree="0" coeff="11.424515"/>
                                    <monomial degree="1" coeff="68.420450"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="58">
                        <movements from_aid="56" to_aid="57">
                            <movement mid="0">
                                <from-point>45</from-point>
                                <to-point>48</to-point>
                                <min-duration>0.587703</min-duration>
                                <max-duration>9.501914</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="314.080750"/>
                                    <monomial degree="0" coeff="6.427891"/>
                                    <monomial degree="1" coeff="61.663138"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>45</from-point>
                                <to-point>47</to-point>
                                <min-duration>1.482171</min-duration>
                                <max-duration>6.512081</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="259.322529"/>
                                    <monomial degree="0" coeff="51.200108"/>
                                    <monomial degree="1" coeff="63.302378"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>45</from-point>
                                <to-point>46</to-point>
                                <min-duration>0.912478</min-duration>
                                <max-duration>12.074945</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="283.083790"/>
                                    <monomial degree="0" coeff="51.489212"/>
                                    <monomial degree="1" coeff="80.450428"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="59">
                        <movements from_aid="54" to_aid="56">
                            <movement mid="0">
                                <from-point>43</from-point>
                                <to-point>45</to-point>
                                <min-duration>0.744164</min-duration>
                                <max-duration>1.288928</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="336.425645"/>
                                    <monomial degree="0" coeff="45.430301"/>
                                    <monomial degree="1" coeff="79.190845"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>44</from-point>
                                <to-point>45</to-point>
                                <min-duration>1.142453</min-duration>
                                <max-duration>8.850143</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="307.486789"/>
                                    <monomial degree="0" coeff="3.581178"/>
                                    <monomial degree="1" coeff="81.875130"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>42</from-point>
                                <to-point>45</to-point>
                                <min-duration>1.411904</min-duration>
                                <max-duration>6.316866</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="269.135372"/>
                                    <monomial degree="0" coeff="9.925782"/>
                                    <monomial degree="1" coeff="73.934238"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="60">
                        <movements from_aid="57" to_aid="53">
                            <movement mid="0">
                                <from-point>47</from-point>
                                <to-point>40</to-point>
                                <min-duration>1.088111</min-duration>
                                <max-duration>5.775583</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="336.918237"/>
                                    <monomial degree="0" coeff="1.149479"/>
                                    <monomial degree="1" coeff="76.907843"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>48</from-point>
                                <to-point>41</to-point>
                                <min-duration>0.765157</min-duration>
                                <max-duration>4.623900</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="291.147852"/>
                                    <monomial degree="0" coeff="22.214417"/>
                                    <monomial degree="1" coeff="62.588332"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>47</from-point>
                                <to-point>39</to-point>
                                <min-duration>1.375699</min-duration>
                                <max-duration>5.822755</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="300.460568"/>
                                    <monomial degree="0" coeff="14.312809"/>
                                    <monomial degree="1" coeff="79.327004"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>47</from-point>
                                <to-point>41</to-point>
                                <min-duration>1.810756</min-duration>
                                <max-duration>5.674500</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="252.187540"/>
                                    <monomial degree="0" coeff="16.551603"/>
                                    <monomial degree="1" coeff="78.220688"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>48</from-point>
                                <to-point>40</to-point>
                                <min-duration>1.520233</min-duration>
                                <max-duration>5.857601</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="290.519366"/>
                                    <monomial degree="0" coeff="49.681888"/>
                                    <monomial degree="1" coeff="74.000316"/>
                                </energy-function>
                            </movement>
                            <movement mid="5">
                                <from-point>48</from-point>
                                <to-point>39</to-point>
                                <min-duration>1.475630</min-duration>
                                <max-duration>4.542934</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="317.139279"/>
                                    <monomial degree="0" coeff="50.578021"/>
                                    <monomial degree="1" coeff="63.367326"/>
                                </energy-function>
                            </movement>
                            <movement mid="6">
                                <from-point>46</from-point>
                                <to-point>41</to-point>
                                <min-duration>1.475699</min-duration>
                                <max-duration>11.411670</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="324.213764"/>
                                    <monomial degree="0" coeff="57.045668"/>
                                    <monomial degree="1" coeff="83.133852"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="65">
                        <movements from_aid="63" to_aid="64">
                            <movement mid="0">
                                <from-point>56</from-point>
                                <to-point>58</to-point>
                                <min-duration>1.896488</min-duration>
                                <max-duration>12.909403</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="294.003926"/>
                                    <monomial degree="0" coeff="9.503825"/>
                                    <monomial degree="1" coeff="62.086003"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>55</from-point>
                                <to-point>59</to-point>
                                <min-duration>1.313283</min-duration>
                                <max-duration>8.332344</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="291.307981"/>
                                    <monomial degree="0" coeff="12.137590"/>
                                    <monomial degree="1" coeff="64.049633"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>56</from-point>
                                <to-point>60</to-point>
                                <min-duration>1.885555</min-duration>
                                <max-duration>11.166935</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="306.990799"/>
                                    <monomial degree="0" coeff="19.609695"/>
                                    <monomial degree="1" coeff="77.182517"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>56</from-point>
                                <to-point>59</to-point>
                                <min-duration>1.209604</min-duration>
                                <max-duration>6.912107</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="339.982683"/>
                                    <monomial degree="0" coeff="18.842108"/>
                                    <monomial degree="1" coeff="62.148645"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>55</from-point>
                                <to-point>58</to-point>
                                <min-duration>0.601906</min-duration>
                                <max-duration>6.612591</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="346.422124"/>
                                    <monomial degree="0" coeff="51.683757"/>
                                    <monomial degree="1" coeff="66.286346"/>
                                </energy-function>
                            </movement>
                            <movement mid="5">
                                <from-point>57</from-point>
                                <to-point>59</to-point>
                                <min-duration>1.627990</min-duration>
                                <max-duration>5.551931</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="325.602788"/>
                                    <monomial degree="0" coeff="36.287185"/>
                                    <monomial degree="1" coeff="60.473891"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="66">
                        <movements from_aid="62" to_aid="63">
                            <movement mid="0">
                                <from-point>54</from-point>
                                <to-point>57</to-point>
                                <min-duration>1.058392</min-duration>
                                <max-duration>3.103832</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="346.720318"/>
                                    <monomial degree="0" coeff="6.413018"/>
                                    <monomial degree="1" coeff="75.874969"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>53</from-point>
                                <to-point>56</to-point>
                                <min-duration>0.829254</min-duration>
                                <max-duration>4.942696</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="278.644176"/>
                                    <monomial degree="0" coeff="14.471320"/>
                                    <monomial degree="1" coeff="74.470940"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>54</from-point>
                                <to-point>55</to-point>
                                <min-duration>0.892075</min-duration>
                                <max-duration>11.912709</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="280.148481"/>
                                    <monomial degree="0" coeff="15.717577"/>
                                    <monomial degree="1" coeff="67.315932"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>52</from-point>
                                <to-point>56</to-point>
                                <min-duration>1.715394</min-duration>
                                <max-duration>7.452621</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="328.676370"/>
                                    <monomial degree="0" coeff="10.006895"/>
                                    <monomial degree="1" coeff="73.482991"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="67">
                        <movements from_aid="64" to_aid="62">
                            <movement mid="0">
                                <from-point>58</from-point>
                                <to-point>53</to-point>
                                <min-duration>0.781961</min-duration>
                                <max-duration>9.060489</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="272.306489"/>
                                    <monomial degree="0" coeff="4.202542"/>
                                    <monomial degree="1" coeff="66.322591"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>59</from-point>
                                <to-point>53</to-point>
                                <min-duration>1.806264</min-duration>
                                <max-duration>7.502939</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="340.755803"/>
                                    <monomial degree="0" coeff="26.219394"/>
                                    <monomial degree="1" coeff="64.682998"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>60</from-point>
                                <to-point>54</to-point>
                                <min-duration>1.880445</min-duration>
                                <max-duration>6.119738</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="282.406897"/>
                                    <monomial degree="0" coeff="23.527235"/>
                                    <monomial degree="1" coeff="76.442666"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>60</from-point>
                                <to-point>53</to-point>
                                <min-duration>1.396493</min-duration>
                                <max-duration>5.490400</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="312.444487"/>
                                    <monomial degree="0" coeff="51.230446"/>
                                    <monomial degree="1" coeff="84.810868"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>58</from-point>
                                <to-point>54</to-point>
                                <min-duration>1.213374</min-duration>
                                <max-duration>5.462921</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="261.613747"/>
                                    <monomial degree="0" coeff="51.455342"/>
                                    <monomial degree="1" coeff="69.301176"/>
                                </energy-function>
                            </movement>
                            <movement mid="5">
                                <from-point>59</from-point>
                                <to-point>52</to-point>
                                <min-duration>0.992719</min-duration>
                                <max-duration>4.484804</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="253.621431"/>
                                    <monomial degree="0" coeff="46.356082"/>
                                    <monomial degree="1" coeff="68.809712"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="68">
                        <movements from_aid="54" to_aid="62">
                            <movement mid="0">
                                <from-point>42</from-point>
                                <to-point>54</to-point>
                                <min-duration>1.125351</min-duration>
                                <max-duration>9.466611</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="263.180297"/>
                                    <monomial degree="0" coeff="24.864109"/>
                                    <monomial degree="1" coeff="64.205894"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>43</from-point>
                                <to-point>53</to-point>
                                <min-duration>1.378493</min-duration>
                                <max-duration>9.824965</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="251.756069"/>
                                    <monomial degree="0" coeff="35.723401"/>
                                    <monomial degree="1" coeff="68.601359"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>44</from-point>
                                <to-point>52</to-point>
                                <min-duration>1.859745</min-duration>
                                <max-duration>13.387450</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="290.261464"/>
                                    <monomial degree="0" coeff="4.423028"/>
                                    <monomial degree="1" coeff="63.200448"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="69">
                        <movements from_aid="54" to_aid="63">
                            <movement mid="0">
                                <from-point>42</from-point>
                                <to-point>57</to-point>
                                <min-duration>1.988480</min-duration>
                                <max-duration>9.541268</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="270.118391"/>
                                    <monomial degree="0" coeff="45.642425"/>
                                    <monomial degree="1" coeff="76.184912"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>42</from-point>
                                <to-point>56</to-point>
                                <min-duration>1.060085</min-duration>
                                <max-duration>5.705954</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="298.962837"/>
                                    <monomial degree="0" coeff="7.039158"/>
                                    <monomial degree="1" coeff="76.521396"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>43</from-point>
                                <to-point>57</to-point>
                                <min-duration>1.459642</min-duration>
                                <max-duration>12.494652</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="278.372413"/>
                                    <monomial degree="0" coeff="7.961745"/>
                                    <monomial degree="1" coeff="71.910644"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>44</from-point>
                                <to-point>55</to-point>
                                <min-duration>1.253020</min-duration>
                                <max-duration>7.103101</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="332.612934"/>
                                    <monomial degree="0" coeff="20.625146"/>
                                    <monomial degree="1" coeff="78.174837"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="70">
                        <movements from_aid="57" to_aid="62">
                            <movement mid="0">
                                <from-point>48</from-point>
                                <to-point>53</to-point>
                                <min-duration>1.451395</min-duration>
                                <max-duration>12.951816</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="294.514249"/>
                                    <monomial degree="0" coeff="59.084349"/>
                                    <monomial degree="1" coeff="70.335086"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>48</from-point>
                                <to-point>52</to-point>
                                <min-duration>1.869126</min-duration>
                                <max-duration>5.882778</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="330.652810"/>
                                    <monomial degree="0" coeff="19.245244"/>
                                    <monomial degree="1" coeff="76.376093"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>48</from-point>
                                <to-point>54</to-point>
                                <min-duration>1.325127</min-duration>
                                <max-duration>1.655612</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="336.983556"/>
                                    <monomial degree="0" coeff="39.182391"/>
                                    <monomial degree="1" coeff="78.004108"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>47</from-point>
                                <to-point>54</to-point>
                                <min-duration>1.782416</min-duration>
                                <max-duration>1.857892</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="285.292947"/>
                                    <monomial degree="0" coeff="56.900188"/>
                                    <monomial degree="1" coeff="80.445887"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>47</from-point>
                                <to-point>52</to-point>
                                <min-duration>1.102090</min-duration>
                                <max-duration>9.607264</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="341.327982"/>
                                    <monomial degree="0" coeff="33.806846"/>
                                    <monomial degree="1" coeff="65.236821"/>
                                </energy-function>
                            </movement>
                            <movement mid="5">
                                <from-point>46</from-point>
                                <to-point>54</to-point>
                                <min-duration>0.789954</min-duration>
                                <max-duration>4.359028</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="298.298999"/>
                                    <monomial degree="0" coeff="36.750200"/>
                                    <monomial degree="1" coeff="79.294485"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="71">
                        <movements from_aid="57" to_aid="63">
                            <movement mid="0">
                                <from-point>47</from-point>
                                <to-point>55</to-point>
                                <min-duration>1.745022</min-duration>
                                <max-duration>1.872975</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="306.134692"/>
                                    <monomial degree="0" coeff="11.222186"/>
                                    <monomial degree="1" coeff="83.063007"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>46</from-point>
                                <to-point>55</to-point>
                                <min-duration>0.887703</min-duration>
                                <max-duration>4.470609</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="257.302132"/>
                                    <monomial degree="0" coeff="3.069635"/>
                                    <monomial degree="1" coeff="66.737335"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>48</from-point>
                                <to-point>55</to-point>
                                <min-duration>0.890476</min-duration>
                                <max-duration>3.599548</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="323.694845"/>
                                    <monomial degree="0" coeff="7.031403"/>
                                    <monomial degree="1" coeff="68.059689"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>48</from-point>
                                <to-point>56</to-point>
                                <min-duration>1.620040</min-duration>
                                <max-duration>10.756329</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="326.766884"/>
                                    <monomial degree="0" coeff="37.289446"/>
                                    <monomial degree="1" coeff="72.894543"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>46</from-point>
                                <to-point>57</to-point>
                                <min-duration>0.826367</min-duration>
                                <max-duration>1.015273</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="251.748816"/>
                                    <monomial degree="0" coeff="44.601461"/>
                                    <monomial degree="1" coeff="64.122636"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="72">
                        <movements from_aid="62" to_aid="61">
                            <movement mid="0">
                                <from-point>52</from-point>
                                <to-point>49</to-point>
                                <min-duration>0.556691</min-duration>
                                <max-duration>1.647552</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="298.629289"/>
                                    <monomial degree="0" coeff="51.415330"/>
                                    <monomial degree="1" coeff="66.563853"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>53</from-point>
                                <to-point>50</to-point>
                                <min-duration>1.223233</min-duration>
                                <max-duration>2.366677</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="266.794039"/>
                                    <monomial degree="0" coeff="30.537241"/>
                                    <monomial degree="1" coeff="75.798573"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>53</from-point>
                                <to-point>49</to-point>
                                <min-duration>0.666315</min-duration>
                                <max-duration>4.400198</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="346.669463"/>
                                    <monomial degree="0" coeff="30.276743"/>
                                    <monomial degree="1" coeff="77.451849"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>53</from-point>
                                <to-point>51</to-point>
                                <min-duration>1.882222</min-duration>
                                <max-duration>2.790771</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="326.254871"/>
                                    <monomial degree="0" coeff="56.790355"/>
                                    <monomial degree="1" coeff="61.644539"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>52</from-point>
                                <to-point>50</to-point>
                                <min-duration>1.869410</min-duration>
                                <max-duration>9.788705</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="279.231065"/>
                                    <monomial degree="0" coeff="36.110178"/>
                                    <monomial degree="1" coeff="65.570414"/>
                                </energy-function>
                            </movement>
                            <movement mid="5">
                                <from-point>52</from-point>
                                <to-point>51</to-point>
                                <min-duration>0.724852</min-duration>
                                <max-duration>9.054113</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="272.785539"/>
                                    <monomial degree="0" coeff="49.671524"/>
                                    <monomial degree="1" coeff="62.917972"/>
                                </energy-function>
                            </movement>
                            <movement mid="6">
                                <from-point>54</from-point>
                                <to-point>51</to-point>
                                <min-duration>0.647503</min-duration>
                                <max-duration>6.715481</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="320.310011"/>
                                    <monomial degree="0" coeff="16.342968"/>
                                    <monomial degree="1" coeff="72.509637"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="73">
                        <movements from_aid="64" to_aid="61">
                            <movement mid="0">
                                <from-point>60</from-point>
                                <to-point>51</to-point>
                                <min-duration>1.454578</min-duration>
                                <max-duration>7.005591</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="289.810657"/>
                                    <monomial degree="0" coeff="35.387774"/>
                                    <monomial degree="1" coeff="64.831596"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>60</from-point>
                                <to-point>49</to-point>
                                <min-duration>0.760936</min-duration>
                                <max-duration>12.398709</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="261.297435"/>
                                    <monomial degree="0" coeff="21.800366"/>
                                    <monomial degree="1" coeff="74.014321"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>60</from-point>
                                <to-point>50</to-point>
                                <min-duration>1.017375</min-duration>
                                <max-duration>11.525983</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="295.507619"/>
                                    <monomial degree="0" coeff="32.189365"/>
                                    <monomial degree="1" coeff="68.436352"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>59</from-point>
                                <to-point>50</to-point>
                                <min-duration>0.867580</min-duration>
                                <max-duration>4.726277</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="264.392680"/>
                                    <monomial degree="0" coeff="8.754471"/>
                                    <monomial degree="1" coeff="73.585237"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>59</from-point>
                                <to-point>49</to-point>
                                <min-duration>1.248196</min-duration>
                                <max-duration>3.832718</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="319.327286"/>
                                    <monomial degree="0" coeff="34.462797"/>
                                    <monomial degree="1" coeff="74.574846"/>
                                </energy-function>
                            </movement>
                            <movement mid="5">
                                <from-point>58</from-point>
                                <to-point>49</to-point>
                                <min-duration>1.565329</min-duration>
                                <max-duration>12.142367</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="255.177049"/>
                                    <monomial degree="0" coeff="2.665249"/>
                                    <monomial degree="1" coeff="66.955185"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="75">
                        <movements from_aid="61" to_aid="74">
                            <movement mid="0">
                                <from-point>51</from-point>
                                <to-point>61</to-point>
                                <min-duration>1.769442</min-duration>
                                <max-duration>8.469533</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="324.702343"/>
                                    <monomial degree="0" coeff="37.708578"/>
                                    <monomial degree="1" coeff="61.810354"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>50</from-point>
                                <to-point>62</to-point>
                                <min-duration>1.929509</min-duration>
                                <max-duration>6.011146</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="323.377468"/>
                                    <monomial degree="0" coeff="55.930745"/>
                                    <monomial degree="1" coeff="77.154946"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>49</from-point>
                                <to-point>62</to-point>
                                <min-duration>1.691074</min-duration>
                                <max-duration>11.967509</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="347.631531"/>
                                    <monomial degree="0" coeff="33.956765"/>
                                    <monomial degree="1" coeff="66.288622"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="76">
                        <movements from_aid="74" to_aid="53">
                            <movement mid="0">
                                <from-point>62</from-point>
                                <to-point>40</to-point>
                                <min-duration>1.128039</min-duration>
                                <max-duration>5.844198</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="262.216419"/>
                                    <monomial degree="0" coeff="9.831906"/>
                                    <monomial degree="1" coeff="67.440892"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>61</from-point>
                                <to-point>41</to-point>
                                <min-duration>1.698499</min-duration>
                                <max-duration>6.408031</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="349.317661"/>
                                    <monomial degree="0" coeff="39.809553"/>
                                    <monomial degree="1" coeff="81.804013"/>
                                </energy-function>
                            </movement>
                            <movement mid="2">
                                <from-point>62</from-point>
                                <to-point>41</to-point>
                                <min-duration>1.793642</min-duration>
                                <max-duration>4.605075</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="300.609602"/>
                                    <monomial degree="0" coeff="10.032328"/>
                                    <monomial degree="1" coeff="82.216210"/>
                                </energy-function>
                            </movement>
                            <movement mid="3">
                                <from-point>61</from-point>
                                <to-point>40</to-point>
                                <min-duration>0.727306</min-duration>
                                <max-duration>7.833186</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="250.678321"/>
                                    <monomial degree="0" coeff="28.015184"/>
                                    <monomial degree="1" coeff="61.063908"/>
                                </energy-function>
                            </movement>
                            <movement mid="4">
                                <from-point>61</from-point>
                                <to-point>39</to-point>
                                <min-duration>0.537831</min-duration>
                                <max-duration>3.474881</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="308.268483"/>
                                    <monomial degree="0" coeff="28.302856"/>
                                    <monomial degree="1" coeff="60.555566"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                    <dynamic-activity aid="77">
                        <movements from_aid="74" to_aid="56">
                            <movement mid="0">
                                <from-point>62</from-point>
                                <to-point>45</to-point>
                                <min-duration>0.966963</min-duration>
                                <max-duration>3.612606</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="329.982524"/>
                                    <monomial degree="0" coeff="2.489370"/>
                                    <monomial degree="1" coeff="69.987503"/>
                                </energy-function>
                            </movement>
                            <movement mid="1">
                                <from-point>61</from-point>
                                <to-point>45</to-point>
                                <min-duration>1.756504</min-duration>
                                <max-duration>7.700802</max-duration>
                                <energy-function>
                                    <monomial degree="-1" coeff="337.288084"/>
                                    <monomial degree="0" coeff="52.754643"/>
                                    <monomial degree="1" coeff="83.568817"/>
                                </energy-function>
                            </movement>
                        </movements>
                    </dynamic-activity>
                </activities>
                <power-saving-modes>
                    <power-mode pid="0">
                        <name>power mode 0</name>
                        <minimal-idle-time>0.000000</minimal-idle-time>
                    </power-mode>
                    <power-mode pid="1">
                        <name>power mode 1</name>
                        <minimal-idle-time>0.914636</minimal-idle-time>
                        <expected-input-power>40.000000</expected-input-power>
                    </power-mode>
                    <power-mode pid="2">
                        <name>power mode 2</name>
                        <minimal-idle-time>21.734165</minimal-idle-time>
                        <expected-input-power>15.000000</expected-input-power>
                    </power-mode>
                </power-saving-modes>
            </robot>
        </robots>
        <inter-robot-operations>
            <operation oid="0">
                <name>Inter-robot operation 0 - bench handover</name>
                <time-compatibility>
                    <time-lag>
                        <from-activity>8</from-activity>
                        <to-activity>45</to-activity>
                        <length>0.000000</length>
                        <height>0</height>
                    </time-lag>
                    <time-lag>
                        <from-activity>43</from-activity>
                        <to-activity>45</to-activity>
                        <length>0.000000</length>
                        <height>0</height>
                    </time-lag>
                    <time-lag>
                        <from-activity>47</from-activity>
                        <to-activity>5</to-activity>
                        <length>0.000000</length>
                        <height>1</height>
                    </time-lag>
                </time-compatibility>
                <spatial-compatibility>
                    <compatible-pair>
                        <location aid="5" lid="1" />
                        <location aid="45" lid="0" />
                    </compatible-pair>
                    <compatible-pair>
                        <location aid="5" lid="0" />
                        <location aid="45" lid="1" />
                    </compatible-pair>
                    <compatible-pair>
                        <location aid="5" lid="1" />
                        <location aid="45" lid="1" />
                    </compatible-pair>
                    <compatible-pair>
                        <location aid="5" lid="1" />
                        <location aid="45" lid="2" />
                    </compatible-pair>
                    <compatible-pair>
                        <location aid="5" lid="2" />
                        <location aid="45" lid="0" />
                    </compatible-pair>
                </spatial-compatibility>
            </operation>
            <operation oid="1">
                <name>Inter-robot operation 1 - bench handover</name>
                <time-compatibility>
                    <time-lag>
                        <from-activity>7</from-activity>
                        <to-activity>56</to-activity>
                        <length>0.000000</length>
                        <height>0</height>
                    </time-lag>
                    <time-lag>
                        <from-activity>42</from-activity>
                        <to-activity>56</to-activity>
                        <length>0.000000</length>
                        <height>0</height>
                    </time-lag>
                    <time-lag>
                        <from-activity>58</from-activity>
                        <to-activity>2</to-activity>
                        <length>0.000000</length>
                        <height>1</height>
                    </time-lag>
                </time-compatibility>
                <spatial-compatibility>
                    <compatible-pair>
                        <location aid="2" lid="1" />
                        <location aid="56" lid="0" />
                    </compatible-pair>
                    <compatible-pair>
                        <location aid="2" lid="2" />
                        <location aid="56" lid="0" />
                    </compatible-pair>
                    <compatible-pair>
                        <location aid="2" lid="0" />
                        <location aid="56" lid="0" />
                    </compatible-pair>
                </spatial-compatibility>
            </operation>
            <operation oid="2">
                <name>Inter-robot operation 2 - bench handover</name>
                <time-compatibility>
                    <time-lag>
                        <from-activity>51</from-activity>
                        <to-activity>53</to-activity>
                        <length>0.000000</length>
                        <height>0</height>
                    </time-lag>
                    <time-lag>
                        <from-activity>55</from-activity>
                        <to-activity>48</to-activity>
                        <length>0.000000</length>
                        <height>1</height>
                    </time-lag>
                </time-compatibility>
                <spatial-compatibility>
                    <compatible-pair>
                        <location aid="48" lid="0" />
                        <location aid="53" lid="0" />
                    </compatible-pair>
                    <compatible-pair>
                        <location aid="48" lid="0" />
                        <location aid="53" lid="2" />
                    </compatible-pair>
                    <compatible-pair>
                        <location aid="48" lid="1" />
                        <location aid="53" lid="1" />
                    </compatible-pair>
                </spatial-compatibility>
            </operation>
        </inter-robot-operations>
        <collision-zones>
            <collision-pair>
                <movement aid="33" mid="0" />
                <movement aid="71" mid="4" />
            </collision-pair>
            <collision-pair>
                <movement aid="67" mid="1" />
                <movement aid="51" mid="1" />
            </collision-pair>
            <collision-pair>
                <location aid="63" lid="2" />
                <movement aid="31" mid="0" />
            </collision-pair>
            <collision-pair>
                <movement aid="76" mid="4" />
                <location aid="2" lid="0" />
            </collision-pair>
            <collision-pair>
                <location aid="24" lid="1" />
                <location aid="45" lid="2" />
            </collision-pair>
            <collision-pair>
                <movement aid="59" mid="2" />
                <location aid="21" lid="0" />
            </collision-pair>
            <collision-pair>
                <movement aid="7" mid="4" />
                <movement aid="49" mid="0" />
            </collision-pair>
            <collision-pair>
                <location aid="45" lid="1" />
                <movement aid="55" mid="5" />
            </collision-pair>
            <collision-pair>
                <movement aid="49" mid="0" />
                <movement aid="69" mid="1" />
            </collision-pair>
            <collision-pair>
                <movement aid="51" mid="2" />
                <movement aid="36" mid="0" />
            </collision-pair>
            <collision-pair>
                <movement aid="49" mid="0" />
                <location aid="16" lid="0" />
            </collision-pair>
            <collision-pair>
                <movement aid="67" mid="5" />
                <location aid="46" lid="0" />
            </collision-pair>
            <collision-pair>
                <movement aid="39" mid="0" />
                <movement aid="49" mid="1" />
            </collision-pair>
            <collision-pair>
                <movement aid="51" mid="2" />
                <location aid="63" lid="2" />
            </collision-pair>
            <collision-pair>
                <movement aid="37" mid="0" />
                <movement aid="75" mid="1" />
            </collision-pair>
            <collision-pair>
                <location aid="46" lid="0" />
                <location aid="61" lid="0" />
            </collision-pair>
            <collision-pair>
                <movement aid="30" mid="1" />
                <location aid="50" lid="1" />
            </collision-pair>
            <collision-pair>
                <movement aid="32" mid="0" />
                <movement aid="76" mid="2" />
            </collision-pair>
            <collision-pair>
                <location aid="48" lid="1" />
                <movement aid="69" mid="0" />
            </collision-pair>
            <collision-pair>
                <movement aid="30" mid="2" />
                <movement aid="70" mid="5" />
            </collision-pair>
            <collision-pair>
                <movement aid="55" mid="6" />
                <location aid="50" lid="1" />
            </collision-pair>
            <collision-pair>
                <movement aid="65" mid="2" />
                <movement aid="3" mid="1" />
            </collision-pair>
            <collision-pair>
                <movement aid="77" mid="0" />
                <movement aid="42" mid="2" />
            </collision-pair>
            <collision-pair>
                <location aid="41" lid="0" />
                <movement aid="77" mid="0" />
            </collision-pair>
            <collision-pair>
                <movement aid="60" mid="0" />
                <movement aid="34" mid="1" />
            </collision-pair>
            <collision-pair>
                <location aid="48" lid="0" />
                <movement aid="20" mid="2" />
            </collision-pair>
            <collision-pair>
                <location aid="46" lid="0" />
                <movement aid="67" mid="2" />
            </collision-pair>
            <collision-pair>
                <location aid="16" lid="0" />
                <movement aid="60" mid="1" />
            </collision-pair>
            <collision-pair>
                <movement aid="60" mid="4" />
                <location aid="4" lid="1" />
            </collision-pair>
        </collision-zones>
        <production-cycle-time>49.713864</production-cycle-time>
    </instance>
</dataset>
