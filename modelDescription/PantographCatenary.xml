<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PantographCatenary" guid="{8cf9db73-cc7c-e6fc-f219-7742ca807005}" description="Pantograph running under an overhead contact line: ANCF contact and messenger wires with droppers, lumped-mass pantograph, penalty or constraint contact, EN 50318 contact-force statistics" author="railfmu" version="0.1.0" generationTool="railfmu 0.1.0" generationDateAndTime="2026-12-22T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PantographCatenary" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kN.s/m" factor="0.001"/>
    </Unit>
    <Unit name="N.s2/m2">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/mm" factor="1e-6"/>
      <DisplayUnit name="MN/m" factor="1e-6"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="km" factor="0.001"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m" displayUnit="mm"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s" displayUnit="km/h"/>
    </SimpleType>
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N" displayUnit="kN"/>
    </SimpleType>
    <SimpleType name="TranslationalStiffness">
      <Real quantity="TranslationalStiffness" unit="N/m" displayUnit="kN/mm"/>
    </SimpleType>
    <SimpleType name="TranslationalDamping">
      <Real quantity="TranslationalDamping" unit="N.s/m" displayUnit="kN.s/m"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="AerodynamicCoefficient">
      <Real quantity="AerodynamicCoefficient" unit="N.s2/m2"/>
    </SimpleType>
    <SimpleType name="Ratio">
      <Real quantity="Ratio" unit="1"/>
    </SimpleType>
    <SimpleType name="MassPerLength">
      <Real quantity="MassPerLength" unit="kg/m"/>
    </SimpleType>
    <SimpleType name="BendingStiffness">
      <Real quantity="BendingStiffness" unit="N.m2"/>
    </SimpleType>
    <SimpleType name="Rate">
      <Real quantity="Rate" unit="1/s"/>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events: initialization, terminations, discarded steps, state restores"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always logged)"/>
    <Category name="logAll" description="All messages, including every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="8" tolerance="1e-6" stepSize="0.002"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="speed" valueReference="0" description="Train speed: the contact point moves along the contact wire at this speed" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h" min="0" max="150" start="69.44444444444444"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="pantograph.uplift_force" valueReference="1" description="Additional (control) uplift force on the lowest frame, on top of pantograph.static_uplift and the aerodynamic force" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="pantograph.base_z" valueReference="2" description="Vertical displacement of the roof mounting (from the vehicle), upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="preset" valueReference="3" description="Reference set of the catenary and pantograph values: EN50318-2002 (EN 50318:2002 reference model) or EN50318-2018-simple (simple AC catenary and three-mass pantograph of EN 50318:2018 = the 2015 PantoCat benchmark); catenary.file and pantograph.file replace its line and pantograph; each value below overrides them when set" causality="parameter" variability="fixed" initial="exact">
      <String start="EN50318-2002"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="catenary.spans" valueReference="4" description="Number of spans (-1: the line&apos;s; 10 in both presets); other counts repeat the line&apos;s spans and supports" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="100" start="-1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="catenary.span_length" valueReference="5" description="Length of every span (-1: the line&apos;s; 60 m / 55 m)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-1" max="500" start="-1"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="contact_wire.mass_per_length" valueReference="6" description="Contact wire mass per length (-1: the line&apos;s; 1.35 kg/m)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MassPerLength" unit="kg/m" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="contact_wire.tension" valueReference="7" description="Contact wire tension (-1: the line&apos;s; 20 kN / 22 kN)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="contact_wire.EA" valueReference="8" description="Contact wire axial stiffness (-1: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="contact_wire.EI" valueReference="9" description="Contact wire bending stiffness (-1: the line&apos;s; 195 N.m2)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="BendingStiffness" unit="N.m2" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="messenger_wire.mass_per_length" valueReference="10" description="Messenger wire mass per length (-1: the line&apos;s; 1.07 / 1.08 kg/m)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MassPerLength" unit="kg/m" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="messenger_wire.tension" valueReference="11" description="Messenger wire tension (-1: the line&apos;s; 16 kN)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="messenger_wire.EA" valueReference="12" description="Messenger wire axial stiffness (-1: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="messenger_wire.EI" valueReference="13" description="Messenger wire bending stiffness (-1: the line&apos;s; 131.7 N.m2)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="BendingStiffness" unit="N.m2" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="catenary.encumbrance" valueReference="14" description="System height at every support (-1: the line&apos;s; 1.2 m)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="catenary.contact_wire_height" valueReference="15" description="Contact wire height at the supports (-1: the line&apos;s; 5.3 m)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="catenary.presag" valueReference="16" description="Largest contact wire pre-sag of every span, mid-way between its outer droppers (-1: the line&apos;s; 0 / 55 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="catenary.droppers" valueReference="17" description="Dropper positions in every span from its first support, increasing, comma-separated, in m (empty: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="dropper.mass_per_length" valueReference="18" description="Dropper mass per length (-1: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MassPerLength" unit="kg/m" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="dropper.stiffness" valueReference="19" description="Dropper stiffness in tension, none in compression (-1: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="dropper.EA" valueReference="20" description="Dropper axial stiffness; when positive a dropper of length l has EA/l instead of dropper.stiffness; 0: use dropper.stiffness (-1: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="clamp.mass_contact" valueReference="21" description="Dropper clamp mass on the contact wire (-1: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="clamp.mass_messenger" valueReference="22" description="Dropper clamp mass on the messenger wire (-1: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="steady_arm.mass" valueReference="23" description="Steady arm mass on the contact wire at a support (-1: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="steady_arm.stiffness" valueReference="24" description="Vertical steady arm stiffness (-1: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="messenger_support.stiffness" valueReference="25" description="Vertical messenger support stiffness (-1: the line&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="damping.alpha" valueReference="26" description="Rayleigh damping, mass-proportional coefficient (-1: the line&apos;s; 0.0125 1/s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Rate" unit="1/s" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="damping.beta" valueReference="27" description="Rayleigh damping, stiffness-proportional coefficient (-1: the line&apos;s; 1e-4 s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="catenary.element_length" valueReference="28" description="Largest finite-element length (-1: the line&apos;s; 1 m); the line may have at most 50 000 nodes per wire" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-1" max="500" start="-1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="stats.first_span" valueReference="29" description="First evaluated span, 1-based (-1: the line&apos;s; 5)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="100" start="-1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="stats.last_span" valueReference="30" description="Last evaluated span, 1-based (-1: the line&apos;s; 6)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="100" start="-1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="pantograph.masses" valueReference="31" description="Number of pantograph masses, 1 to 3 (-1: the pantograph&apos;s; more through pantograph.file)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="3" start="-1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="pantograph.m1" valueReference="32" description="Pan-head mass (-1: the pantograph&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="pantograph.k1" valueReference="33" description="Stiffness between the head and the next mass (-1: the pantograph&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="pantograph.c1" valueReference="34" description="Damping between the head and the next mass (-1: the pantograph&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDamping" unit="N.s/m" displayUnit="kN.s/m" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="pantograph.m2" valueReference="35" description="Second mass: the frame (2 masses) or the upper frame (3 masses) (-1: the pantograph&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="pantograph.k2" valueReference="36" description="Stiffness below the second mass (to the roof for 2 masses) (-1: the pantograph&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="pantograph.c2" valueReference="37" description="Damping below the second mass (-1: the pantograph&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDamping" unit="N.s/m" displayUnit="kN.s/m" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="pantograph.m3" valueReference="38" description="Lower frame mass (3 masses only) (-1: the pantograph&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="pantograph.k3" valueReference="39" description="Lower frame to roof stiffness (3 masses only) (-1: the pantograph&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="pantograph.c3" valueReference="40" description="Lower frame to roof damping (3 masses only) (-1: the pantograph&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDamping" unit="N.s/m" displayUnit="kN.s/m" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="pantograph.static_uplift" valueReference="41" description="Static uplift force on the lowest frame (-1: the pantograph&apos;s; 120 N / 70 N)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Force" unit="N" displayUnit="kN" min="-1" start="-1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="pantograph.aero_coefficient" valueReference="42" description="Aerodynamic uplift c V^2 on the lowest frame (negative: the pantograph&apos;s; 0 / 0.012571)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AerodynamicCoefficient" unit="N.s2/m2" max="1" start="-1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="contact.stiffness" valueReference="43" description="Penalty stiffness of the elastic contact formulation (EN 50318: 50 kN/m)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm" min="1" start="50000"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="contact.formulation" valueReference="44" description="ECF: penalty contact, loss of contact allowed; CCF: Lagrange multiplier, no separation" causality="parameter" variability="fixed" initial="exact">
      <String start="ECF"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="pantograph.start_position" valueReference="45" description="Position of the contact point along the catenary at the start (0: the first support)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="solver.step" valueReference="46" description="Largest integration step of catenary and pantograph, and the sampling interval of the statistics: a communication step H takes ceil(H/solver.step) equal substeps, the inputs ramped linearly over it" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" min="1e-6" max="0.01" start="0.002"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="catenary.length" valueReference="47" description="Length of the modelled catenary; the pantograph must stay on it" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="contact_wire.wave_speed" valueReference="48" description="Wave propagation speed on the contact wire, sqrt(T/rho A)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Velocity" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="contact.force" valueReference="49" description="Contact force between pan-head and contact wire (unfiltered)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="contact.force_filtered" valueReference="50" description="Contact force low-pass filtered at 20 Hz (4th-order Butterworth)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="contact.loss" valueReference="51" description="The pan-head has lost contact with the wire" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="contact.position" valueReference="52" description="Distance of the contact point along the catenary from the first support" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="pantograph.head_z" valueReference="53" description="Height of the pan-head above the rail" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="contact_wire.uplift" valueReference="54" description="Uplift of the contact wire at the contact point, from its static position" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="pantograph.base_force" valueReference="55" description="Force of the pantograph on the roof, positive downwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="stats.mean" valueReference="56" description="Mean of the filtered contact force over the evaluated spans (so far)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="stats.std" valueReference="57" description="Standard deviation of the filtered contact force over the evaluated spans" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="stats.max" valueReference="58" description="Maximum of the filtered contact force over the evaluated spans" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="stats.min" valueReference="59" description="Minimum of the filtered contact force over the evaluated spans" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="stats.stat_max" valueReference="60" description="Statistical maximum, mean + 3 std" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="stats.stat_min" valueReference="61" description="Statistical minimum, mean - 3 std" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="stats.loss_percent" valueReference="62" description="Share of the time in the evaluated spans with loss of contact, in percent" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="stats.support_uplift_max" valueReference="63" description="Largest uplift of the contact wire at a support of the evaluated spans" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="solver.rho_inf" valueReference="64" description="Spectral radius at infinite frequency of the generalised-alpha integrator of catenary and pantograph: 1 is the trapezoidal rule (no numerical damping), below 1 damps the highest frequencies; -1: 1 for ECF, 0 for CCF (whose multiplier needs damping)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1" max="1" start="-1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="catenary.wires" valueReference="65" description="linearised: wires linearised about the static state, droppers (tension-only) and contact exact, one solve per step; exact: the wires&apos; geometrically exact elastic forces by modified Newton (about 4 times slower, same EN 50318 statistics within 1 N)" causality="parameter" variability="fixed" initial="exact">
      <String start="linearised"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="catenary.file" valueReference="66" description="Line file (JSON): an absolute path or a file in the FMU&apos;s resources (lines/EN50318-2002.json, lines/EN50318-2018-simple.json: the presets&apos; lines); empty: the preset&apos;s line. The catenary parameters above override it when set" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="pantograph.file" valueReference="67" description="Pantograph file (JSON, 1 to 8 lumped masses): an absolute path or a file in the FMU&apos;s resources (pantographs/EN50318-2002.json, pantographs/EN50318-2018.json: the presets&apos; pantographs); empty: the preset&apos;s. The pantograph parameters above override it when set" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="pantograph.count" valueReference="68" description="Number of raised pantographs, 1 to 3, all of pantograph.file&apos;s design: the first has the variables without an index (pantograph.base_z, contact.force, stats.std, ...), the trailing ones pantograph[k].*, at pantograph[k].offset behind it; they run over the same line and see each other&apos;s waves" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="pantograph.head_half_width" valueReference="69" description="Half the length of the pan-head across the track (EN 50367: 1600 mm head, 0.8 m): a contact point further out from the head&apos;s centre (contact.lateral) is a dewirement, the step ends with fmi2Discard" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0.05" max="1.5" start="0.8"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="pantograph.base_y" valueReference="70" description="Lateral displacement of the pantograph (the pan-head&apos;s centre) from the track centre line, positive to the left (from the vehicle)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="contact.lateral" valueReference="71" description="Lateral position of the contact point on the pan-head from its centre, positive to the left: the stagger of the contact wire (linear between its supports) less pantograph.base_y" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="probe.position" valueReference="72" description="A fixed point of the contact wire, its distance along the catenary from the first support, whose uplift probe.uplift reports (the mid-span of a span, for the wave that the pantograph leaves there)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="probe.uplift" valueReference="73" description="Uplift of the contact wire at the fixed point probe.position, from its static position" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="pantograph[2].offset" valueReference="74" description="Distance of this pantograph behind the first along the train (used when pantograph.count reaches it; larger than the one before)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0" max="2000" start="200"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="pantograph[2].uplift_force" valueReference="75" description="Additional (control) uplift force on its lowest frame, as pantograph.uplift_force" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN" start="0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="pantograph[2].base_z" valueReference="76" description="Vertical displacement of its roof mounting, upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="pantograph[2].base_y" valueReference="77" description="Its lateral displacement from the track centre line, positive to the left" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="pantograph[2].contact.force" valueReference="78" description="Its contact force (unfiltered)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="pantograph[2].contact.force_filtered" valueReference="79" description="Its contact force low-pass filtered at 20 Hz (4th-order Butterworth)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="pantograph[2].contact.loss" valueReference="80" description="Its pan-head has lost contact with the wire" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="pantograph[2].contact.position" valueReference="81" description="Distance of its contact point along the catenary from the first support" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="pantograph[2].contact.lateral" valueReference="82" description="Lateral position of its contact point on its pan-head, as contact.lateral" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="pantograph[2].head_z" valueReference="83" description="Height of its pan-head above the rail" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="pantograph[2].contact_wire.uplift" valueReference="84" description="Uplift of the contact wire at its contact point, from its static position" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="pantograph[2].base_force" valueReference="85" description="Its force on the roof, positive downwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="pantograph[2].stats.mean" valueReference="86" description="Mean of its filtered contact force over the evaluated spans (so far)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="pantograph[2].stats.std" valueReference="87" description="Standard deviation of its filtered contact force over the evaluated spans" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="pantograph[2].stats.max" valueReference="88" description="Maximum of its filtered contact force over the evaluated spans" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="pantograph[2].stats.min" valueReference="89" description="Minimum of its filtered contact force over the evaluated spans" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="pantograph[2].stats.stat_max" valueReference="90" description="Its statistical maximum, mean + 3 std" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="pantograph[2].stats.stat_min" valueReference="91" description="Its statistical minimum, mean - 3 std" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="pantograph[2].stats.loss_percent" valueReference="92" description="Share of the time in the evaluated spans with loss of its contact, in percent" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="pantograph[2].stats.support_uplift_max" valueReference="93" description="Largest uplift of the contact wire at a support of the evaluated spans while this pantograph is the nearest to it" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="pantograph[3].offset" valueReference="94" description="Distance of this pantograph behind the first along the train (used when pantograph.count reaches it; larger than the one before)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0" max="2000" start="400"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="pantograph[3].uplift_force" valueReference="95" description="Additional (control) uplift force on its lowest frame, as pantograph.uplift_force" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" displayUnit="kN" start="0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="pantograph[3].base_z" valueReference="96" description="Vertical displacement of its roof mounting, upwards" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="pantograph[3].base_y" valueReference="97" description="Its lateral displacement from the track centre line, positive to the left" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="pantograph[3].contact.force" valueReference="98" description="Its contact force (unfiltered)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="pantograph[3].contact.force_filtered" valueReference="99" description="Its contact force low-pass filtered at 20 Hz (4th-order Butterworth)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="pantograph[3].contact.loss" valueReference="100" description="Its pan-head has lost contact with the wire" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="pantograph[3].contact.position" valueReference="101" description="Distance of its contact point along the catenary from the first support" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="pantograph[3].contact.lateral" valueReference="102" description="Lateral position of its contact point on its pan-head, as contact.lateral" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="pantograph[3].head_z" valueReference="103" description="Height of its pan-head above the rail" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="pantograph[3].contact_wire.uplift" valueReference="104" description="Uplift of the contact wire at its contact point, from its static position" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="pantograph[3].base_force" valueReference="105" description="Its force on the roof, positive downwards" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="pantograph[3].stats.mean" valueReference="106" description="Mean of its filtered contact force over the evaluated spans (so far)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="pantograph[3].stats.std" valueReference="107" description="Standard deviation of its filtered contact force over the evaluated spans" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="pantograph[3].stats.max" valueReference="108" description="Maximum of its filtered contact force over the evaluated spans" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="pantograph[3].stats.min" valueReference="109" description="Minimum of its filtered contact force over the evaluated spans" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="pantograph[3].stats.stat_max" valueReference="110" description="Its statistical maximum, mean + 3 std" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="pantograph[3].stats.stat_min" valueReference="111" description="Its statistical minimum, mean - 3 std" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="pantograph[3].stats.loss_percent" valueReference="112" description="Share of the time in the evaluated spans with loss of its contact, in percent" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Ratio" unit="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="pantograph[3].stats.support_uplift_max" valueReference="113" description="Largest uplift of the contact wire at a support of the evaluated spans while this pantograph is the nearest to it" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="catenary.spans.used" valueReference="114" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="catenary.span_length.used" valueReference="115" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="contact_wire.mass_per_length.used" valueReference="116" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="MassPerLength" unit="kg/m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="contact_wire.tension.used" valueReference="117" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="contact_wire.EA.used" valueReference="118" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="contact_wire.EI.used" valueReference="119" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="BendingStiffness" unit="N.m2"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="messenger_wire.mass_per_length.used" valueReference="120" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="MassPerLength" unit="kg/m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="messenger_wire.tension.used" valueReference="121" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="messenger_wire.EA.used" valueReference="122" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="messenger_wire.EI.used" valueReference="123" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="BendingStiffness" unit="N.m2"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="catenary.encumbrance.used" valueReference="124" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="catenary.contact_wire_height.used" valueReference="125" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="catenary.presag.used" valueReference="126" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="dropper.mass_per_length.used" valueReference="127" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="MassPerLength" unit="kg/m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="dropper.stiffness.used" valueReference="128" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="dropper.EA.used" valueReference="129" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="clamp.mass_contact.used" valueReference="130" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="clamp.mass_messenger.used" valueReference="131" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="steady_arm.mass.used" valueReference="132" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="steady_arm.stiffness.used" valueReference="133" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="messenger_support.stiffness.used" valueReference="134" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="damping.alpha.used" valueReference="135" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Rate" unit="1/s"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="damping.beta.used" valueReference="136" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="catenary.element_length.used" valueReference="137" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="stats.first_span.used" valueReference="138" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="stats.last_span.used" valueReference="139" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="pantograph.masses.used" valueReference="140" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="pantograph.m1.used" valueReference="141" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="pantograph.k1.used" valueReference="142" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="pantograph.c1.used" valueReference="143" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="TranslationalDamping" unit="N.s/m" displayUnit="kN.s/m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="pantograph.m2.used" valueReference="144" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="pantograph.k2.used" valueReference="145" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="pantograph.c2.used" valueReference="146" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="TranslationalDamping" unit="N.s/m" displayUnit="kN.s/m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="pantograph.m3.used" valueReference="147" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="pantograph.k3.used" valueReference="148" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="TranslationalStiffness" unit="N/m" displayUnit="kN/mm"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="pantograph.c3.used" valueReference="149" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="TranslationalDamping" unit="N.s/m" displayUnit="kN.s/m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="pantograph.static_uplift.used" valueReference="150" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="Force" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="pantograph.aero_coefficient.used" valueReference="151" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real declaredType="AerodynamicCoefficient" unit="N.s2/m2"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="solver.rho_inf.used" valueReference="152" description="Value in force of the parameter named without .used: its own where set, else the line&apos;s or the pantograph&apos;s (per span or support: the largest; a stage the pantograph lacks: 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="50" dependencies="" dependenciesKind=""/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="" dependenciesKind=""/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="" dependenciesKind=""/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="72" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="" dependenciesKind=""/>
      <Unknown index="80" dependencies="" dependenciesKind=""/>
      <Unknown index="81" dependencies="" dependenciesKind=""/>
      <Unknown index="82" dependencies="" dependenciesKind=""/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="" dependenciesKind=""/>
      <Unknown index="87" dependencies="" dependenciesKind=""/>
      <Unknown index="88" dependencies="" dependenciesKind=""/>
      <Unknown index="89" dependencies="" dependenciesKind=""/>
      <Unknown index="90" dependencies="" dependenciesKind=""/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="" dependenciesKind=""/>
      <Unknown index="94" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="" dependenciesKind=""/>
      <Unknown index="104" dependencies="" dependenciesKind=""/>
      <Unknown index="105" dependencies="" dependenciesKind=""/>
      <Unknown index="106" dependencies="" dependenciesKind=""/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="108" dependencies="" dependenciesKind=""/>
      <Unknown index="109" dependencies="" dependenciesKind=""/>
      <Unknown index="110" dependencies="" dependenciesKind=""/>
      <Unknown index="111" dependencies="" dependenciesKind=""/>
      <Unknown index="112" dependencies="" dependenciesKind=""/>
      <Unknown index="113" dependencies="" dependenciesKind=""/>
      <Unknown index="114" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="72"/>
      <Unknown index="74"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
