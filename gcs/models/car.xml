<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>36</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.9500000000000000e-01</minHitRate>
    <maxFalseAlarm>5.0000000000000000e-01</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode></featureParams>
  <stageNum>12</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.227456093e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 4.951861873e-02</internalNodes>
          <leafValues>
            -6.052141786e-01 7.019438148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 6.802525371e-03</internalNodes>
          <leafValues>
            -6.516067386e-01 4.187394381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -1.124093160e-01</internalNodes>
          <leafValues>
            8.405013680e-01 -3.100509346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -1.242362559e-01</internalNodes>
          <leafValues>
            9.263638258e-01 -2.281509638e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -7.647566497e-03</internalNodes>
          <leafValues>
            -9.203529954e-01 3.313838542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 5.060601979e-03</internalNodes>
          <leafValues>
            2.361828834e-01 -9.064834714e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-9.450845122e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 -6.759943068e-02</internalNodes>
          <leafValues>
            7.137452960e-01 -4.689312279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -1.575470902e-02</internalNodes>
          <leafValues>
            4.771684110e-01 -5.059134364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -1.096022576e-01</internalNodes>
          <leafValues>
            4.679924846e-01 -4.859880507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 8.961655200e-03</internalNodes>
          <leafValues>
            2.060179412e-01 -9.120593071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -6.731204223e-03</internalNodes>
          <leafValues>
            -8.435009718e-01 2.032967061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 8.432378061e-03</internalNodes>
          <leafValues>
            1.833558232e-01 -7.467373610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.825657785e-01</internalNodes>
          <leafValues>
            8.402038813e-01 -2.732230127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -2.083754539e-01</internalNodes>
          <leafValues>
            -8.350204825e-01 2.891178727e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.277807593e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 -5.027085077e-03</internalNodes>
          <leafValues>
            5.937336683e-01 -5.453237295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -1.786325127e-02</internalNodes>
          <leafValues>
            3.862862587e-01 -5.571056604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 9.041039273e-03</internalNodes>
          <leafValues>
            2.384744585e-01 -9.087412953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -3.209896851e-03</internalNodes>
          <leafValues>
            -7.708451748e-01 2.093259394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -3.913982213e-02</internalNodes>
          <leafValues>
            -7.820649147e-01 2.112361491e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.110013247e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 17 -2.508618236e-01</internalNodes>
          <leafValues>
            8.456913829e-01 -2.811459005e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 8.337924257e-03</internalNodes>
          <leafValues>
            2.414550632e-01 -8.576685786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -9.090115130e-02</internalNodes>
          <leafValues>
            3.215197027e-01 -5.358369946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -4.562635906e-03</internalNodes>
          <leafValues>
            -8.830420971e-01 1.945372671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 6.183764897e-03</internalNodes>
          <leafValues>
            -6.019435525e-01 2.013286054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -2.176628262e-02</internalNodes>
          <leafValues>
            5.082933903e-01 -3.456087708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 1.120632663e-01</internalNodes>
          <leafValues>
            -1.267002970e-01 7.784646153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 2.437188989e-03</internalNodes>
          <leafValues>
            1.608613282e-01 -8.264845014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -1.998747932e-03</internalNodes>
          <leafValues>
            -6.601627469e-01 1.739403456e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 4.357176367e-03</internalNodes>
          <leafValues>
            -4.249689877e-01 2.830261290e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.113316536e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 17 -2.791298628e-01</internalNodes>
          <leafValues>
            8.113636374e-01 -2.288461477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -9.311759472e-02</internalNodes>
          <leafValues>
            7.715598941e-01 -1.758902818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 4.460276570e-03</internalNodes>
          <leafValues>
            -5.506424308e-01 2.952598035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -3.065889468e-03</internalNodes>
          <leafValues>
            5.234979391e-01 -2.724874318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 7.647771854e-03</internalNodes>
          <leafValues>
            1.520679891e-01 -7.972109914e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -2.883621491e-02</internalNodes>
          <leafValues>
            3.130789995e-01 -4.839213789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -1.915394887e-02</internalNodes>
          <leafValues>
            6.163531542e-01 -2.474167496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 4.656997509e-03</internalNodes>
          <leafValues>
            2.348195463e-01 -8.452960849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 1.075076908e-01</internalNodes>
          <leafValues>
            -2.468042672e-01 6.599328518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -6.687994301e-02</internalNodes>
          <leafValues>
            7.053611279e-01 -1.269742846e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -3.025611164e-03</internalNodes>
          <leafValues>
            -8.150163293e-01 1.391553134e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.247233510e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 37 -7.755655795e-03</internalNodes>
          <leafValues>
            4.614121616e-01 -3.879429400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 2.188861370e-03</internalNodes>
          <leafValues>
            2.001682818e-01 -8.261232972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 2.274874598e-02</internalNodes>
          <leafValues>
            1.508029103e-01 -8.671353459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -1.443872601e-02</internalNodes>
          <leafValues>
            2.354575545e-01 -4.939612448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -3.872456495e-03</internalNodes>
          <leafValues>
            5.437771082e-01 -2.506336272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.253210590e-03</internalNodes>
          <leafValues>
            1.462747604e-01 -8.368172050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 1.939206272e-01</internalNodes>
          <leafValues>
            6.549871713e-02 -9.232230186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -1.638205256e-03</internalNodes>
          <leafValues>
            -6.888711452e-01 1.630480289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 6.799101830e-02</internalNodes>
          <leafValues>
            -3.492340446e-01 3.075948060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 7.470814139e-02</internalNodes>
          <leafValues>
            -2.229161710e-01 6.656152010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 3.027268499e-02</internalNodes>
          <leafValues>
            -1.413037628e-01 8.062261939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 2.688243389e-01</internalNodes>
          <leafValues>
            -1.270343661e-01 8.728303313e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.252513170e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 49 1.027814299e-02</internalNodes>
          <leafValues>
            -4.461376667e-01 4.048641026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -5.434932560e-02</internalNodes>
          <leafValues>
            3.393258154e-01 -4.341976345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -2.743863035e-03</internalNodes>
          <leafValues>
            5.230349898e-01 -2.586194873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 6.530400366e-03</internalNodes>
          <leafValues>
            1.111527160e-01 -8.055450320e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 1.005036943e-02</internalNodes>
          <leafValues>
            1.061140448e-01 -8.954393268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -4.233008251e-03</internalNodes>
          <leafValues>
            -8.422001004e-01 1.012315005e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -1.223663241e-02</internalNodes>
          <leafValues>
            5.695843697e-01 -1.733660549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 2.580361068e-02</internalNodes>
          <leafValues>
            -4.801841080e-01 2.802972496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 2.137024514e-02</internalNodes>
          <leafValues>
            -1.857549548e-01 6.417555213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 8.176054806e-03</internalNodes>
          <leafValues>
            -4.165174067e-01 3.580384254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -2.165828086e-02</internalNodes>
          <leafValues>
            4.944674671e-01 -2.518239319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -1.170631777e-02</internalNodes>
          <leafValues>
            4.844160676e-01 -2.427624464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -3.565818071e-02</internalNodes>
          <leafValues>
            4.372707307e-01 -2.557535768e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 2.107037697e-03</internalNodes>
          <leafValues>
            1.756332070e-01 -8.469343185e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.207244873e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 61 4.871528596e-03</internalNodes>
          <leafValues>
            -4.657210410e-01 3.414211571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -3.933084663e-04</internalNodes>
          <leafValues>
            4.341521263e-01 -3.068120182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -5.064801872e-02</internalNodes>
          <leafValues>
            -8.078618050e-01 1.513188630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 6.825953024e-04</internalNodes>
          <leafValues>
            1.512333304e-01 -6.541236043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -2.052154596e-04</internalNodes>
          <leafValues>
            -6.354917288e-01 2.259989828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -9.711191058e-03</internalNodes>
          <leafValues>
            1.355065554e-01 -5.506587625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -1.792261153e-01</internalNodes>
          <leafValues>
            -8.050405979e-01 1.215290055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 6.614357978e-02</internalNodes>
          <leafValues>
            -3.562466502e-01 3.085805178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.479947823e-04</internalNodes>
          <leafValues>
            1.861466914e-01 -5.834258199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 2.747989446e-02</internalNodes>
          <leafValues>
            -2.391339689e-01 7.003118992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -2.977055684e-02</internalNodes>
          <leafValues>
            2.407922298e-01 -5.059455633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -2.768017002e-04</internalNodes>
          <leafValues>
            -6.936451197e-01 1.160998717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -4.771545529e-03</internalNodes>
          <leafValues>
            5.562964678e-01 -1.867076010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -5.938158184e-02</internalNodes>
          <leafValues>
            -8.574234247e-01 1.223990843e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.233893037e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 75 -2.777828369e-03</internalNodes>
          <leafValues>
            3.790322542e-01 -3.730158806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -1.406515948e-04</internalNodes>
          <leafValues>
            -5.598825812e-01 2.161261439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 1.084153354e-02</internalNodes>
          <leafValues>
            -3.518354297e-01 3.623912334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 2.713779686e-04</internalNodes>
          <leafValues>
            1.868520081e-01 -6.539679170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -3.577610711e-03</internalNodes>
          <leafValues>
            3.607711494e-01 -2.932718098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -2.282426693e-03</internalNodes>
          <leafValues>
            6.166809201e-01 -2.234985828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 5.157564767e-03</internalNodes>
          <leafValues>
            -5.720831156e-01 2.181644887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -1.759532315e-04</internalNodes>
          <leafValues>
            -7.660946250e-01 1.279991120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 3.647744283e-02</internalNodes>
          <leafValues>
            -1.874548197e-01 6.844973564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 2.366459370e-02</internalNodes>
          <leafValues>
            -1.927896142e-01 4.903006256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -2.692413032e-01</internalNodes>
          <leafValues>
            6.855676770e-01 -1.513040811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -1.955417916e-02</internalNodes>
          <leafValues>
            4.102420211e-01 -2.597964406e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.028576255e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 85 1.475118566e-02</internalNodes>
          <leafValues>
            -1.470180303e-01 5.431754589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -2.543852024e-04</internalNodes>
          <leafValues>
            -6.969912052e-01 2.107467800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 1.429689728e-04</internalNodes>
          <leafValues>
            2.088450491e-01 -5.793136954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -7.811131421e-03</internalNodes>
          <leafValues>
            -7.531437278e-01 9.164454788e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -6.453759037e-03</internalNodes>
          <leafValues>
            -7.757194638e-01 1.219759956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 7.239289582e-03</internalNodes>
          <leafValues>
            1.306235492e-01 -7.314672470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -2.814870477e-01</internalNodes>
          <leafValues>
            -8.167557716e-01 9.831574559e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -2.647798881e-02</internalNodes>
          <leafValues>
            6.089738011e-01 -2.002530843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 7.991729304e-03</internalNodes>
          <leafValues>
            -4.033234119e-01 3.564102352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 1.990552992e-02</internalNodes>
          <leafValues>
            -2.471999675e-01 4.063939452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -5.844897591e-03</internalNodes>
          <leafValues>
            5.396823883e-01 -2.809553444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 3.020329168e-04</internalNodes>
          <leafValues>
            2.083170414e-01 -5.933987498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -6.337574683e-03</internalNodes>
          <leafValues>
            4.249332547e-01 -2.057613432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 1.039256155e-02</internalNodes>
          <leafValues>
            -1.714507192e-01 5.471795797e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 1.608868130e-02</internalNodes>
          <leafValues>
            -2.061610371e-01 5.010204911e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-5.899251699e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 98 -2.004112350e-03</internalNodes>
          <leafValues>
            7.064777613e-01 2.782324143e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -1.124898205e-03</internalNodes>
          <leafValues>
            3.509150743e-01 -3.253530860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -1.299269032e-03</internalNodes>
          <leafValues>
            -8.619453907e-01 1.157573536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 1.738294214e-02</internalNodes>
          <leafValues>
            -2.694239914e-01 3.681127727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 4.103682470e-03</internalNodes>
          <leafValues>
            -1.928675920e-01 5.731405020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 2.737721428e-03</internalNodes>
          <leafValues>
            -1.973544061e-01 7.522035837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 8.763067890e-04</internalNodes>
          <leafValues>
            -4.382814169e-01 2.772825062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 1.896658167e-02</internalNodes>
          <leafValues>
            -2.409028858e-01 5.108580589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 3.025584854e-03</internalNodes>
          <leafValues>
            -1.949311048e-01 4.753661156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 9.745154530e-03</internalNodes>
          <leafValues>
            -2.024912834e-01 5.878859162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -4.512472544e-03</internalNodes>
          <leafValues>
            -7.697814703e-01 1.521764994e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 3.679485235e-05</internalNodes>
          <leafValues>
            2.125411034e-01 -4.769147038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 5.050596595e-02</internalNodes>
          <leafValues>
            1.138556749e-01 -7.644938827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -1.381966379e-02</internalNodes>
          <leafValues>
            1.842929721e-01 -5.074597597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 6.295808591e-03</internalNodes>
          <leafValues>
            -1.885975003e-01 5.406494737e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>5.048061907e-02</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 113 3.101820359e-03</internalNodes>
          <leafValues>
            8.308687806e-01 -5.000000000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -8.497647941e-03</internalNodes>
          <leafValues>
            -5.950672030e-01 4.665525258e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -7.239375263e-03</internalNodes>
          <leafValues>
            6.056191921e-01 -2.117393017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -3.119456116e-03</internalNodes>
          <leafValues>
            -4.526244700e-01 2.954305708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -5.424551782e-04</internalNodes>
          <leafValues>
            3.041248024e-01 -4.005077481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 2.790934406e-03</internalNodes>
          <leafValues>
            2.759907544e-01 -4.513829648e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 1.039558835e-02</internalNodes>
          <leafValues>
            -3.557372689e-01 4.133511782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.141871605e-02</internalNodes>
          <leafValues>
            -7.164579034e-01 1.716898084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -2.481932461e-04</internalNodes>
          <leafValues>
            -6.903704405e-01 1.431934983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 1.547052991e-03</internalNodes>
          <leafValues>
            -3.345657587e-01 3.474571109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -3.014484828e-04</internalNodes>
          <leafValues>
            -5.749300718e-01 1.847572923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -1.195524633e-02</internalNodes>
          <leafValues>
            4.631528854e-01 -2.473092377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -1.296840142e-02</internalNodes>
          <leafValues>
            3.274324536e-01 -4.587004185e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          9 2 12 12 -1.0</_>
        <_>
          13 2 4 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 18 2 -1.0</_>
        <_>
          27 8 9 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 15 -1.0</_>
        <_>
          4 0 4 15 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 15 5 -1.0</_>
        <_>
          19 5 5 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 19 6 -1.0</_>
        <_>
          11 7 19 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 5 6 6 -1.0</_>
        <_>
          24 7 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 4 -1.0</_>
        <_>
          6 0 6 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 24 11 -1.0</_>
        <_>
          20 0 8 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 12 6 -1.0</_>
        <_>
          18 9 12 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 4 9 6 -1.0</_>
        <_>
          22 7 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 15 7 -1.0</_>
        <_>
          18 6 5 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 24 15 -1.0</_>
        <_>
          19 0 12 15 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 10 1 -1.0</_>
        <_>
          19 6 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 15 6 -1.0</_>
        <_>
          7 10 5 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 22 1 -1.0</_>
        <_>
          18 7 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 23 2 -1.0</_>
        <_>
          9 9 23 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 24 6 -1.0</_>
        <_>
          24 7 12 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 15 11 -1.0</_>
        <_>
          19 2 5 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 22 1 -1.0</_>
        <_>
          19 8 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 16 -1.0</_>
        <_>
          6 0 6 16 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 11 4 -1.0</_>
        <_>
          19 7 11 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 20 2 -1.0</_>
        <_>
          26 9 10 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 2 9 12 -1.0</_>
        <_>
          30 2 3 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 3 12 11 -1.0</_>
        <_>
          27 3 4 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 15 2 -1.0</_>
        <_>
          8 8 15 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 22 2 -1.0</_>
        <_>
          3 8 22 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 12 1 -1.0</_>
        <_>
          13 7 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 31 4 -1.0</_>
        <_>
          3 2 31 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 16 1 -1.0</_>
        <_>
          26 8 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 0 7 3 -1.0</_>
        <_>
          24 1 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 24 1 -1.0</_>
        <_>
          19 7 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 15 7 -1.0</_>
        <_>
          7 0 5 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 15 -1.0</_>
        <_>
          3 1 2 15 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 10 4 -1.0</_>
        <_>
          15 10 10 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 27 4 -1.0</_>
        <_>
          3 14 27 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 4 10 10 -1.0</_>
        <_>
          31 4 5 10 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 26 2 -1.0</_>
        <_>
          2 7 13 1 2.0</_>
        <_>
          15 8 13 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 8 6 4 -1.0</_>
        <_>
          21 8 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 24 2 -1.0</_>
        <_>
          5 7 12 1 2.0</_>
        <_>
          17 8 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 30 5 -1.0</_>
        <_>
          16 2 10 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 15 4 -1.0</_>
        <_>
          7 1 5 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 13 8 3 -1.0</_>
        <_>
          24 14 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 9 2 -1.0</_>
        <_>
          13 8 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 26 15 -1.0</_>
        <_>
          18 1 13 15 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 19 2 -1.0</_>
        <_>
          11 8 19 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 12 12 -1.0</_>
        <_>
          13 4 4 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 25 4 -1.0</_>
        <_>
          0 14 25 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 9 9 -1.0</_>
        <_>
          19 4 3 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 18 10 -1.0</_>
        <_>
          24 2 6 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 5 6 4 -1.0</_>
        <_>
          24 5 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 15 9 -1.0</_>
        <_>
          6 7 5 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 3 -1.0</_>
        <_>
          2 4 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 5 9 6 -1.0</_>
        <_>
          21 7 9 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 11 4 -1.0</_>
        <_>
          14 6 11 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 3 6 8 -1.0</_>
        <_>
          32 3 2 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 18 3 -1.0</_>
        <_>
          27 5 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 15 6 -1.0</_>
        <_>
          18 5 5 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 12 2 -1.0</_>
        <_>
          13 8 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 13 -1.0</_>
        <_>
          5 0 2 13 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 4 12 -1.0</_>
        <_>
          8 3 2 12 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 16 2 -1.0</_>
        <_>
          15 8 16 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 6 10 1 -1.0</_>
        <_>
          25 6 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 1 2 -1.0</_>
        <_>
          10 1 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 14 7 -1.0</_>
        <_>
          12 0 7 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 5 1 8 -1.0</_>
        <_>
          28 9 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 7 1 4 -1.0</_>
        <_>
          28 9 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 18 5 -1.0</_>
        <_>
          6 6 6 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 24 14 -1.0</_>
        <_>
          21 1 12 14 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 12 15 -1.0</_>
        <_>
          14 1 4 15 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 2 2 -1.0</_>
        <_>
          15 8 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 15 10 -1.0</_>
        <_>
          18 2 5 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 30 7 -1.0</_>
        <_>
          16 0 10 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 5 1 4 -1.0</_>
        <_>
          28 7 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 7 3 -1.0</_>
        <_>
          4 14 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 27 2 -1.0</_>
        <_>
          15 0 9 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 10 4 6 -1.0</_>
        <_>
          22 10 2 3 2.0</_>
        <_>
          24 13 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 9 10 -1.0</_>
        <_>
          11 1 3 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 7 1 4 -1.0</_>
        <_>
          29 9 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 13 2 -1.0</_>
        <_>
          6 1 13 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 2 6 -1.0</_>
        <_>
          10 3 1 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 3 1 -1.0</_>
        <_>
          14 8 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 12 11 -1.0</_>
        <_>
          21 3 4 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 9 14 -1.0</_>
        <_>
          17 2 3 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 15 9 -1.0</_>
        <_>
          18 3 5 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 8 4 -1.0</_>
        <_>
          4 11 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 12 2 -1.0</_>
        <_>
          12 6 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 2 2 -1.0</_>
        <_>
          15 6 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 30 4 -1.0</_>
        <_>
          2 8 30 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 22 1 -1.0</_>
        <_>
          25 8 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 24 1 -1.0</_>
        <_>
          19 6 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 26 16 -1.0</_>
        <_>
          17 0 13 16 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 2 6 12 -1.0</_>
        <_>
          32 2 3 12 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 0 8 4 -1.0</_>
        <_>
          32 0 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 12 3 -1.0</_>
        <_>
          15 6 4 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 4 3 -1.0</_>
        <_>
          3 2 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 16 3 -1.0</_>
        <_>
          14 14 16 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 6 6 -1.0</_>
        <_>
          21 6 3 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 9 8 -1.0</_>
        <_>
          18 4 3 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 8 1 -1.0</_>
        <_>
          19 8 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 6 2 -1.0</_>
        <_>
          7 1 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 6 3 -1.0</_>
        <_>
          12 6 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 9 10 -1.0</_>
        <_>
          11 4 3 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 7 -1.0</_>
        <_>
          8 3 1 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 10 2 -1.0</_>
        <_>
          18 7 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 8 1 -1.0</_>
        <_>
          25 9 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 24 2 -1.0</_>
        <_>
          8 15 24 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 3 11 -1.0</_>
        <_>
          6 4 1 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 6 7 -1.0</_>
        <_>
          9 3 2 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 6 4 -1.0</_>
        <_>
          4 9 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 1 15 -1.0</_>
        <_>
          21 5 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 20 2 -1.0</_>
        <_>
          25 8 10 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 30 5 -1.0</_>
        <_>
          16 0 10 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 3 13 -1.0</_>
        <_>
          7 2 1 13 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 16 2 -1.0</_>
        <_>
          4 8 16 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 17 9 -1.0</_>
        <_>
          6 7 17 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 10 8 3 -1.0</_>
        <_>
          32 10 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 12 4 -1.0</_>
        <_>
          8 9 12 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 9 4 1 -1.0</_>
        <_>
          20 9 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 3 8 -1.0</_>
        <_>
          6 7 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 5 6 7 -1.0</_>
        <_>
          32 5 3 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 21 4 -1.0</_>
        <_>
          4 5 21 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 6 2 4 -1.0</_>
        <_>
          27 6 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 9 2 -1.0</_>
        <_>
          12 1 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 6 2 4 -1.0</_>
        <_>
          26 8 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 9 5 -1.0</_>
        <_>
          3 7 3 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 8 12 -1.0</_>
        <_>
          7 4 4 12 2.0</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
