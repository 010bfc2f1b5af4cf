<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>14</height>
  <width>48</width>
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
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.338256240e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -1.319953203e-01</internalNodes>
          <leafValues>
            7.115507126e-01 -4.582819641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -8.188769221e-03</internalNodes>
          <leafValues>
            -8.018627763e-01 2.930455506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -4.174206778e-02</internalNodes>
          <leafValues>
            5.902981758e-01 -3.033120334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -4.332149774e-02</internalNodes>
          <leafValues>
            5.354248881e-01 -2.872040868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 3.443146124e-03</internalNodes>
          <leafValues>
            2.835654020e-01 -8.278913498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -7.998010144e-03</internalNodes>
          <leafValues>
            -7.860537171e-01 1.658355147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -2.041156031e-02</internalNodes>
          <leafValues>
            5.572162867e-01 -2.998145819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -3.535564989e-03</internalNodes>
          <leafValues>
            -8.166345954e-01 1.707700193e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 7.408449892e-04</internalNodes>
          <leafValues>
            1.642162204e-01 -8.886856437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 1.970454864e-02</internalNodes>
          <leafValues>
            1.401450932e-01 -7.782485485e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.062359333e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 10 -1.247562021e-01</internalNodes>
          <leafValues>
            6.334448457e-01 -3.780439198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -6.283424795e-03</internalNodes>
          <leafValues>
            -8.069238067e-01 2.321110517e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -4.976262897e-02</internalNodes>
          <leafValues>
            6.208541393e-01 -3.045089245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -1.769490913e-02</internalNodes>
          <leafValues>
            -7.858426571e-01 2.703726292e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 7.153161801e-03</internalNodes>
          <leafValues>
            -3.388399482e-01 5.429466963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 7.668165024e-03</internalNodes>
          <leafValues>
            2.477051169e-01 -7.287108302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 9.200269356e-03</internalNodes>
          <leafValues>
            -2.568207085e-01 6.170428991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 5.011259578e-03</internalNodes>
          <leafValues>
            1.878628582e-01 -8.075351715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -2.148726955e-03</internalNodes>
          <leafValues>
            -8.291669488e-01 1.349857897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 1.460613962e-02</internalNodes>
          <leafValues>
            1.493137330e-01 -8.918865323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -5.080250092e-03</internalNodes>
          <leafValues>
            -8.413257003e-01 1.111954674e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.261878610e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 20 1.018223912e-02</internalNodes>
          <leafValues>
            -3.348484933e-01 6.499999762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -9.641543776e-02</internalNodes>
          <leafValues>
            5.626440048e-01 -2.845546901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -1.088648569e-02</internalNodes>
          <leafValues>
            3.458390236e-01 -4.177424610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -1.211743336e-02</internalNodes>
          <leafValues>
            5.250639915e-01 -3.189176023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 7.548520807e-03</internalNodes>
          <leafValues>
            1.930417120e-01 -8.705093265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 6.271898746e-03</internalNodes>
          <leafValues>
            1.414547265e-01 -8.575228453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -3.126820084e-03</internalNodes>
          <leafValues>
            -8.251659870e-01 1.663334668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -1.051115803e-02</internalNodes>
          <leafValues>
            -8.490564823e-01 1.215690672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -2.566117421e-02</internalNodes>
          <leafValues>
            4.424112141e-01 -3.251520395e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.135916710e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 10 -1.824793518e-01</internalNodes>
          <leafValues>
            6.125490069e-01 -2.866055071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 1.578502357e-02</internalNodes>
          <leafValues>
            -3.531049490e-01 4.328597188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 3.322441131e-03</internalNodes>
          <leafValues>
            1.888108104e-01 -6.883709431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -8.145428263e-03</internalNodes>
          <leafValues>
            6.100955009e-01 -1.947895736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 9.641943499e-03</internalNodes>
          <leafValues>
            1.435440183e-01 -7.646321654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -7.817195356e-02</internalNodes>
          <leafValues>
            5.392271876e-01 -2.271148562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 6.689915434e-03</internalNodes>
          <leafValues>
            -2.297539562e-01 5.678501129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -5.035399459e-03</internalNodes>
          <leafValues>
            -8.208475709e-01 1.742787212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 4.726978950e-03</internalNodes>
          <leafValues>
            -2.684700489e-01 4.590403438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -5.648459774e-03</internalNodes>
          <leafValues>
            -8.374451399e-01 1.296384037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 1.492626499e-02</internalNodes>
          <leafValues>
            1.164969504e-01 -8.045679927e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -9.001282044e-03</internalNodes>
          <leafValues>
            -5.624608397e-01 1.660585105e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -7.921459153e-03</internalNodes>
          <leafValues>
            4.721783400e-01 -2.413385659e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.105771661e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 40 3.532109549e-03</internalNodes>
          <leafValues>
            -3.257042170e-01 4.282407463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -2.022520872e-03</internalNodes>
          <leafValues>
            -6.780454516e-01 1.847418845e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -5.483920686e-03</internalNodes>
          <leafValues>
            4.705196619e-01 -2.802787423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 2.888694638e-03</internalNodes>
          <leafValues>
            -2.972507775e-01 4.371243417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 4.986337852e-03</internalNodes>
          <leafValues>
            -2.760295272e-01 4.258353114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.262770733e-03</internalNodes>
          <leafValues>
            -7.853461504e-01 1.238159388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -5.207266193e-03</internalNodes>
          <leafValues>
            -8.138524294e-01 1.477728337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 7.555842400e-03</internalNodes>
          <leafValues>
            1.215352938e-01 -8.468345404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 1.933179155e-04</internalNodes>
          <leafValues>
            1.195356548e-01 -5.568472147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 1.029754803e-02</internalNodes>
          <leafValues>
            1.076577604e-01 -6.844443083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -5.087029561e-02</internalNodes>
          <leafValues>
            3.554370403e-01 -2.536044121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 4.060709849e-03</internalNodes>
          <leafValues>
            -2.645690441e-01 3.936067224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 2.706604544e-03</internalNodes>
          <leafValues>
            -2.730567157e-01 3.406456113e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -2.765284444e-04</internalNodes>
          <leafValues>
            -5.053504705e-01 1.922241002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -8.369345218e-03</internalNodes>
          <leafValues>
            5.393981934e-01 -1.713736206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -1.954352297e-02</internalNodes>
          <leafValues>
            2.974711061e-01 -2.814206481e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-9.691907167e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 55 3.957240582e-01</internalNodes>
          <leafValues>
            -2.228875607e-01 6.740442514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 1.681398600e-02</internalNodes>
          <leafValues>
            1.392263174e-01 -9.033103585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -2.104539890e-03</internalNodes>
          <leafValues>
            -7.447540164e-01 1.482089758e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -2.294629440e-02</internalNodes>
          <leafValues>
            4.954170585e-01 -2.060584128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 2.567081479e-03</internalNodes>
          <leafValues>
            -2.846020460e-01 4.552124441e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -2.741831122e-03</internalNodes>
          <leafValues>
            4.236018062e-01 -2.005325407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 3.410826903e-03</internalNodes>
          <leafValues>
            -2.666063011e-01 4.276633263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 2.101607248e-02</internalNodes>
          <leafValues>
            1.352044046e-01 -8.219320774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -5.345860869e-02</internalNodes>
          <leafValues>
            3.976403177e-01 -2.538512945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -5.095758662e-02</internalNodes>
          <leafValues>
            4.417963922e-01 -2.015613168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -6.507158279e-02</internalNodes>
          <leafValues>
            7.201751471e-01 -1.540699601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 2.417565556e-03</internalNodes>
          <leafValues>
            2.234760672e-01 -5.924108624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 4.215931986e-03</internalNodes>
          <leafValues>
            -2.063054442e-01 4.837554097e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 4.730330035e-02</internalNodes>
          <leafValues>
            -1.475914419e-01 6.070163250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -4.430989176e-02</internalNodes>
          <leafValues>
            4.046651423e-01 -2.257339954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 4.844999872e-03</internalNodes>
          <leafValues>
            -1.499507725e-01 4.742437601e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.069006801e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 71 -4.406080022e-02</internalNodes>
          <leafValues>
            4.320652187e-01 -2.515822649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 8.057411760e-03</internalNodes>
          <leafValues>
            2.095985562e-01 -4.798823595e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 4.413742572e-04</internalNodes>
          <leafValues>
            1.314437687e-01 -7.024846673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -9.819187690e-04</internalNodes>
          <leafValues>
            -7.413896322e-01 1.223072484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 2.579393797e-02</internalNodes>
          <leafValues>
            1.118320450e-01 -8.492553830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -1.078848448e-02</internalNodes>
          <leafValues>
            4.977534413e-01 -1.787875742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 1.995401690e-03</internalNodes>
          <leafValues>
            -2.524885535e-01 4.268689156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -1.125100814e-02</internalNodes>
          <leafValues>
            -8.198571801e-01 1.329873651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -2.656344138e-02</internalNodes>
          <leafValues>
            2.852917314e-01 -3.041753769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 2.959391801e-03</internalNodes>
          <leafValues>
            -3.776710331e-01 1.846695542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -5.470142234e-03</internalNodes>
          <leafValues>
            -6.662400365e-01 1.200949997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 5.893068388e-03</internalNodes>
          <leafValues>
            7.642708719e-02 -9.073608518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 1.674687676e-02</internalNodes>
          <leafValues>
            -1.398838609e-01 6.044444442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 7.384689525e-03</internalNodes>
          <leafValues>
            -2.110238075e-01 3.498246670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -8.634136617e-02</internalNodes>
          <leafValues>
            3.756881952e-01 -2.492459416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -9.197153151e-03</internalNodes>
          <leafValues>
            4.249667823e-01 -1.897064298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 3.545560641e-03</internalNodes>
          <leafValues>
            1.025148258e-01 -8.009745479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -2.034157049e-03</internalNodes>
          <leafValues>
            3.152865171e-01 -2.229852676e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.303602934e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 88 1.001752913e-02</internalNodes>
          <leafValues>
            -2.526487410e-01 4.010349214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.052520890e-02</internalNodes>
          <leafValues>
            2.692046463e-01 -3.110976815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 1.591757638e-03</internalNodes>
          <leafValues>
            1.083827466e-01 -6.992031932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.049221828e-04</internalNodes>
          <leafValues>
            -4.285971224e-01 1.890661567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 8.728720248e-03</internalNodes>
          <leafValues>
            9.767401218e-02 -7.441096902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -3.793097567e-03</internalNodes>
          <leafValues>
            2.946600318e-01 -2.532759011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 1.214819681e-02</internalNodes>
          <leafValues>
            -1.402848065e-01 6.453830600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -3.848667722e-03</internalNodes>
          <leafValues>
            -7.967255116e-01 1.342005581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 2.674296964e-03</internalNodes>
          <leafValues>
            -3.225446045e-01 2.070600986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -5.022415891e-03</internalNodes>
          <leafValues>
            5.086277127e-01 -1.640213579e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -1.183524961e-03</internalNodes>
          <leafValues>
            -5.416317582e-01 1.504344046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 5.375404842e-03</internalNodes>
          <leafValues>
            1.042874083e-01 -5.632777214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 9.624633822e-04</internalNodes>
          <leafValues>
            -2.282202393e-01 2.741802037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -3.269711137e-01</internalNodes>
          <leafValues>
            5.409080982e-01 -1.106102541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 1.656170469e-03</internalNodes>
          <leafValues>
            -2.585050464e-01 3.100299239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -6.247145124e-03</internalNodes>
          <leafValues>
            2.889518440e-01 -2.692645490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -2.271952108e-02</internalNodes>
          <leafValues>
            3.559760451e-01 -2.028495073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.729801297e-02</internalNodes>
          <leafValues>
            -5.850378275e-01 1.159819663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -9.056327399e-04</internalNodes>
          <leafValues>
            1.794496328e-01 -3.071425259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -5.584178958e-03</internalNodes>
          <leafValues>
            -6.043237448e-01 9.443047643e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 2.355403081e-02</internalNodes>
          <leafValues>
            5.756803975e-02 -9.197077751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -1.635221532e-03</internalNodes>
          <leafValues>
            -5.788555741e-01 8.113039285e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -5.272094859e-04</internalNodes>
          <leafValues>
            -4.898783267e-01 1.173354611e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>25</maxWeakCount>
      <stageThreshold>-1.169888616e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 109 5.229160655e-03</internalNodes>
          <leafValues>
            -2.792321146e-01 3.747072518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 2.169957617e-03</internalNodes>
          <leafValues>
            1.233787909e-01 -6.660733223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -7.345211226e-03</internalNodes>
          <leafValues>
            2.632482052e-01 -2.800467014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 5.422469694e-04</internalNodes>
          <leafValues>
            -3.264605403e-01 2.352460474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 1.604157686e-02</internalNodes>
          <leafValues>
            -1.043479145e-01 6.425878406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -6.630003452e-03</internalNodes>
          <leafValues>
            4.549602270e-01 -1.498117894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 8.643537760e-03</internalNodes>
          <leafValues>
            9.191547334e-02 -7.690016627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 1.811534516e-03</internalNodes>
          <leafValues>
            -1.966238171e-01 3.304029405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -1.733532757e-03</internalNodes>
          <leafValues>
            -7.240275741e-01 8.555425704e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 8.724924177e-03</internalNodes>
          <leafValues>
            -1.422921419e-01 5.585229993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -1.671468094e-02</internalNodes>
          <leafValues>
            3.077631593e-01 -1.888369918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -3.714222461e-02</internalNodes>
          <leafValues>
            3.284299672e-01 -2.223784178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -1.671561226e-02</internalNodes>
          <leafValues>
            3.682947755e-01 -2.551195025e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -4.232120700e-03</internalNodes>
          <leafValues>
            -6.663854122e-01 1.011666432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 3.143090010e-02</internalNodes>
          <leafValues>
            -1.286436319e-01 5.610525608e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -9.523004293e-02</internalNodes>
          <leafValues>
            6.687139869e-01 -9.638483822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -7.507480041e-05</internalNodes>
          <leafValues>
            -4.073799551e-01 1.734674126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -7.972947322e-03</internalNodes>
          <leafValues>
            2.256927341e-01 -2.728977799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -9.878665209e-03</internalNodes>
          <leafValues>
            -8.086454272e-01 8.975457400e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 1.367896199e-01</internalNodes>
          <leafValues>
            -1.075411215e-01 7.289121151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 1.928433194e-04</internalNodes>
          <leafValues>
            1.725639701e-01 -3.868178725e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -3.450148273e-03</internalNodes>
          <leafValues>
            2.774333656e-01 -2.182914466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -3.763588145e-03</internalNodes>
          <leafValues>
            -6.297774911e-01 7.965580374e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 7.264531683e-03</internalNodes>
          <leafValues>
            -1.265802234e-01 4.315846860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 1.427881769e-03</internalNodes>
          <leafValues>
            -2.322303802e-01 2.892732620e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-9.667130709e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 132 5.491951481e-03</internalNodes>
          <leafValues>
            -1.313131303e-01 4.503816664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 1.724650525e-02</internalNodes>
          <leafValues>
            -2.703501880e-01 2.758044302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -7.915604860e-02</internalNodes>
          <leafValues>
            5.384411216e-01 -1.360972673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 4.859310016e-02</internalNodes>
          <leafValues>
            -1.613864601e-01 4.206538200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -2.456865739e-03</internalNodes>
          <leafValues>
            -7.482933402e-01 7.619169354e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 1.505059423e-03</internalNodes>
          <leafValues>
            -1.709619761e-01 3.645880818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 1.338127302e-03</internalNodes>
          <leafValues>
            1.123815626e-01 -8.027281761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -5.387743935e-03</internalNodes>
          <leafValues>
            3.891864419e-01 -2.203401178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -5.436124280e-03</internalNodes>
          <leafValues>
            -9.613428116e-01 9.554342180e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -9.785337746e-02</internalNodes>
          <leafValues>
            8.786610961e-01 -7.742437720e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 3.575596958e-02</internalNodes>
          <leafValues>
            8.354720473e-02 -7.412222624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 1.346492954e-02</internalNodes>
          <leafValues>
            8.813880384e-02 -5.782669187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -3.210526193e-04</internalNodes>
          <leafValues>
            -4.254904091e-01 1.427128017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 5.159482360e-03</internalNodes>
          <leafValues>
            -1.209310144e-01 4.687685668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 7.252348587e-03</internalNodes>
          <leafValues>
            -1.142975166e-01 5.717027783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 4.742395878e-01</internalNodes>
          <leafValues>
            -9.199450165e-02 5.938118696e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -1.554470509e-03</internalNodes>
          <leafValues>
            2.763872445e-01 -1.941923499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 1.954625547e-02</internalNodes>
          <leafValues>
            -9.452135861e-02 6.094488502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 4.669697490e-03</internalNodes>
          <leafValues>
            1.439590156e-01 -3.883533180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -2.766394988e-03</internalNodes>
          <leafValues>
            -4.990795851e-01 9.861209989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 1.977568492e-02</internalNodes>
          <leafValues>
            -1.033105105e-01 5.047648549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -5.021526944e-03</internalNodes>
          <leafValues>
            2.375984043e-01 -2.353881598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 2.088489234e-01</internalNodes>
          <leafValues>
            -9.349308163e-02 6.109994650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 1.239927020e-03</internalNodes>
          <leafValues>
            -1.820372492e-01 3.184154928e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>27</maxWeakCount>
      <stageThreshold>-6.300195456e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 155 -3.073332459e-02</internalNodes>
          <leafValues>
            7.234957218e-01 1.966966987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -8.687908761e-03</internalNodes>
          <leafValues>
            3.415983915e-01 -2.514759600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 4.495327920e-02</internalNodes>
          <leafValues>
            -2.215746939e-01 3.252433240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 8.126648143e-03</internalNodes>
          <leafValues>
            -2.981875241e-01 2.119871825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -5.227880552e-03</internalNodes>
          <leafValues>
            2.465812415e-01 -2.401610464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 5.399775691e-03</internalNodes>
          <leafValues>
            -1.641016752e-01 3.823279440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 2.625355497e-03</internalNodes>
          <leafValues>
            -1.776300669e-01 3.400624692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 1.112984493e-02</internalNodes>
          <leafValues>
            8.529611677e-02 -6.057182550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -1.343329204e-03</internalNodes>
          <leafValues>
            -8.590317369e-01 5.777520686e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 2.356948797e-03</internalNodes>
          <leafValues>
            1.024003178e-01 -5.532606840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -8.549278602e-03</internalNodes>
          <leafValues>
            -7.048233151e-01 7.124297321e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 1.797633767e-01</internalNodes>
          <leafValues>
            -8.742642403e-02 7.697632313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 3.189515322e-02</internalNodes>
          <leafValues>
            -1.184188798e-01 4.516328573e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -1.622653008e-02</internalNodes>
          <leafValues>
            -8.600178361e-01 7.300832868e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -6.160221994e-03</internalNodes>
          <leafValues>
            2.225956470e-01 -2.702440023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -3.342854325e-03</internalNodes>
          <leafValues>
            3.260684907e-01 -1.906112283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -1.122118346e-02</internalNodes>
          <leafValues>
            5.776621103e-01 -9.188075364e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 9.323341073e-04</internalNodes>
          <leafValues>
            -2.281295210e-01 2.451420277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -2.137988806e-03</internalNodes>
          <leafValues>
            2.477476299e-01 -2.738041282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 6.950896699e-03</internalNodes>
          <leafValues>
            -1.108565703e-01 5.529123545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 4.106638022e-03</internalNodes>
          <leafValues>
            -2.908124626e-01 2.086152881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -2.759172276e-05</internalNodes>
          <leafValues>
            2.342405021e-01 -2.582666278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 1.948515652e-03</internalNodes>
          <leafValues>
            -1.195933297e-01 4.756122530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 3.798187478e-03</internalNodes>
          <leafValues>
            1.146803275e-01 -5.675821304e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 1.419329830e-02</internalNodes>
          <leafValues>
            5.870197713e-02 -7.690955400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -1.635774411e-02</internalNodes>
          <leafValues>
            6.903267503e-01 -8.491087705e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -1.409592805e-03</internalNodes>
          <leafValues>
            -5.241625309e-01 1.160260737e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-3.015064597e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 180 9.729014710e-03</internalNodes>
          <leafValues>
            7.208099961e-01 -8.378378153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 5.248421803e-04</internalNodes>
          <leafValues>
            -2.719321251e-01 4.448164403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 1.057852805e-02</internalNodes>
          <leafValues>
            -1.818459481e-01 4.814753532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -3.074500128e-04</internalNodes>
          <leafValues>
            -5.520145297e-01 1.531582773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -3.544685314e-04</internalNodes>
          <leafValues>
            -4.034727514e-01 1.903912574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 8.807630278e-03</internalNodes>
          <leafValues>
            -1.467791200e-01 6.298433542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -2.026401926e-03</internalNodes>
          <leafValues>
            3.503558636e-01 -2.121903002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 3.680221271e-03</internalNodes>
          <leafValues>
            -1.665811092e-01 4.218770862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 3.616644826e-04</internalNodes>
          <leafValues>
            -2.726016641e-01 3.702681661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 1.814250648e-01</internalNodes>
          <leafValues>
            -1.657243818e-01 4.877085984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 4.196314141e-03</internalNodes>
          <leafValues>
            2.136148214e-01 -3.423761129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 5.537591875e-03</internalNodes>
          <leafValues>
            9.851122648e-02 -7.949602604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -4.564082192e-04</internalNodes>
          <leafValues>
            4.336430430e-01 -1.858044118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 1.004809048e-03</internalNodes>
          <leafValues>
            -2.344237566e-01 2.900721133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -1.048640534e-02</internalNodes>
          <leafValues>
            3.615923524e-01 -2.048659623e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -2.339761704e-03</internalNodes>
          <leafValues>
            4.381267726e-01 -1.660226732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 1.490723342e-03</internalNodes>
          <leafValues>
            1.723323017e-01 -4.154183567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -2.537966892e-02</internalNodes>
          <leafValues>
            2.552989721e-01 -3.031755388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -8.350158110e-03</internalNodes>
          <leafValues>
            4.348258972e-01 -1.398055851e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 4.110308364e-03</internalNodes>
          <leafValues>
            -2.894468307e-01 2.300207168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -2.207081765e-02</internalNodes>
          <leafValues>
            3.192140758e-01 -1.881466657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -3.882032633e-02</internalNodes>
          <leafValues>
            7.209568620e-01 -1.136072427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -4.115248565e-03</internalNodes>
          <leafValues>
            -8.019275665e-01 1.015856341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.313183166e-04</internalNodes>
          <leafValues>
            1.373063922e-01 -4.661085010e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          21 2 24 11 -1.0</_>
        <_>
          33 2 12 11 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 20 2 -1.0</_>
        <_>
          15 6 10 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 4 12 7 -1.0</_>
        <_>
          40 4 4 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 3 12 9 -1.0</_>
        <_>
          36 3 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 12 1 -1.0</_>
        <_>
          18 7 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 18 4 -1.0</_>
        <_>
          17 5 6 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 2 9 11 -1.0</_>
        <_>
          31 2 3 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 5 5 4 -1.0</_>
        <_>
          35 7 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 6 2 2 -1.0</_>
        <_>
          35 7 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 12 14 -1.0</_>
        <_>
          16 0 4 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 1 18 12 -1.0</_>
        <_>
          33 1 9 12 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 21 2 -1.0</_>
        <_>
          14 6 7 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 12 13 -1.0</_>
        <_>
          21 1 6 13 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 14 2 -1.0</_>
        <_>
          15 2 14 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 8 7 -1.0</_>
        <_>
          21 3 4 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 15 3 -1.0</_>
        <_>
          13 1 15 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 8 3 -1.0</_>
        <_>
          17 7 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 14 3 -1.0</_>
        <_>
          15 7 14 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 12 6 -1.0</_>
        <_>
          18 4 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 15 2 -1.0</_>
        <_>
          17 7 5 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 7 4 -1.0</_>
        <_>
          12 2 7 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 1 18 11 -1.0</_>
        <_>
          36 1 6 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 16 8 -1.0</_>
        <_>
          1 6 8 4 2.0</_>
        <_>
          9 10 8 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 3 6 9 -1.0</_>
        <_>
          41 3 3 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 9 3 -1.0</_>
        <_>
          16 5 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 5 8 4 -1.0</_>
        <_>
          33 7 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 5 6 4 -1.0</_>
        <_>
          34 7 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 8 7 -1.0</_>
        <_>
          18 2 4 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 14 8 -1.0</_>
        <_>
          2 0 7 4 2.0</_>
        <_>
          9 4 7 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 10 3 -1.0</_>
        <_>
          25 5 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 15 3 -1.0</_>
        <_>
          4 12 15 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 12 5 -1.0</_>
        <_>
          19 3 4 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 1 12 10 -1.0</_>
        <_>
          40 1 4 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 16 3 -1.0</_>
        <_>
          5 12 16 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 12 3 -1.0</_>
        <_>
          18 4 4 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 11 18 2 -1.0</_>
        <_>
          25 11 9 1 2.0</_>
        <_>
          34 12 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 31 3 -1.0</_>
        <_>
          14 7 31 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 44 3 -1.0</_>
        <_>
          0 7 44 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 12 14 -1.0</_>
        <_>
          22 0 6 14 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 10 4 -1.0</_>
        <_>
          4 8 5 2 2.0</_>
        <_>
          9 10 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 3 4 -1.0</_>
        <_>
          19 2 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 4 6 6 -1.0</_>
        <_>
          35 6 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 4 4 -1.0</_>
        <_>
          10 12 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 7 8 2 -1.0</_>
        <_>
          44 7 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 2 6 12 -1.0</_>
        <_>
          40 2 2 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 7 5 2 -1.0</_>
        <_>
          35 8 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 18 2 -1.0</_>
        <_>
          16 6 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 12 3 -1.0</_>
        <_>
          19 5 4 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 5 1 4 -1.0</_>
        <_>
          37 7 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 12 5 -1.0</_>
        <_>
          15 9 4 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 2 12 10 -1.0</_>
        <_>
          35 2 6 10 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 2 6 7 -1.0</_>
        <_>
          38 2 2 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 4 6 5 -1.0</_>
        <_>
          35 4 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 10 3 -1.0</_>
        <_>
          9 2 10 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 16 8 -1.0</_>
        <_>
          4 6 8 4 2.0</_>
        <_>
          12 10 8 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 45 8 -1.0</_>
        <_>
          15 2 15 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 12 6 -1.0</_>
        <_>
          17 5 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 6 6 -1.0</_>
        <_>
          19 6 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 9 7 -1.0</_>
        <_>
          3 4 3 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 6 3 -1.0</_>
        <_>
          4 6 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 4 -1.0</_>
        <_>
          16 12 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 14 2 -1.0</_>
        <_>
          12 12 14 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 9 11 -1.0</_>
        <_>
          22 2 3 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 2 12 10 -1.0</_>
        <_>
          39 2 4 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 1 12 13 -1.0</_>
        <_>
          35 1 4 13 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 3 10 5 -1.0</_>
        <_>
          41 3 5 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 10 2 -1.0</_>
        <_>
          24 7 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 12 2 -1.0</_>
        <_>
          4 3 6 1 2.0</_>
        <_>
          10 4 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 20 4 -1.0</_>
        <_>
          6 2 20 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 0 12 12 -1.0</_>
        <_>
          32 0 4 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          39 3 6 7 -1.0</_>
        <_>
          41 3 2 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 24 4 -1.0</_>
        <_>
          11 12 24 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 12 14 -1.0</_>
        <_>
          14 0 4 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 6 8 2 -1.0</_>
        <_>
          35 7 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 12 13 -1.0</_>
        <_>
          18 1 4 13 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 11 3 -1.0</_>
        <_>
          10 1 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 8 3 -1.0</_>
        <_>
          9 1 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 15 4 -1.0</_>
        <_>
          17 7 5 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 5 15 8 -1.0</_>
        <_>
          38 5 5 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 16 1 -1.0</_>
        <_>
          10 6 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 3 7 6 -1.0</_>
        <_>
          34 5 7 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 9 2 -1.0</_>
        <_>
          17 8 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 13 3 -1.0</_>
        <_>
          16 2 13 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 1 6 10 -1.0</_>
        <_>
          39 1 2 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 24 6 -1.0</_>
        <_>
          30 4 12 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 9 18 4 -1.0</_>
        <_>
          23 9 9 2 2.0</_>
        <_>
          32 11 9 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 12 1 -1.0</_>
        <_>
          19 8 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 7 2 -1.0</_>
        <_>
          15 11 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 12 2 -1.0</_>
        <_>
          7 4 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 3 15 3 -1.0</_>
        <_>
          38 3 5 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 5 9 2 -1.0</_>
        <_>
          34 6 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 6 9 -1.0</_>
        <_>
          24 0 2 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 10 3 4 -1.0</_>
        <_>
          26 12 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 9 3 -1.0</_>
        <_>
          9 2 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 26 3 -1.0</_>
        <_>
          16 6 26 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 18 8 -1.0</_>
        <_>
          13 6 9 4 2.0</_>
        <_>
          22 10 9 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 6 3 -1.0</_>
        <_>
          8 2 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 10 3 -1.0</_>
        <_>
          15 8 10 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 6 7 -1.0</_>
        <_>
          14 4 2 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 5 6 2 -1.0</_>
        <_>
          39 5 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 0 24 14 -1.0</_>
        <_>
          32 0 8 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 3 6 6 -1.0</_>
        <_>
          37 3 2 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 7 8 4 -1.0</_>
        <_>
          36 7 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 4 12 8 -1.0</_>
        <_>
          30 4 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 13 24 1 -1.0</_>
        <_>
          28 13 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 8 6 -1.0</_>
        <_>
          1 6 8 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 2 3 9 -1.0</_>
        <_>
          34 5 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 9 12 -1.0</_>
        <_>
          21 0 3 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 18 1 -1.0</_>
        <_>
          18 5 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 4 -1.0</_>
        <_>
          11 2 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 6 7 4 -1.0</_>
        <_>
          34 8 7 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 7 18 1 -1.0</_>
        <_>
          35 7 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 7 6 3 -1.0</_>
        <_>
          36 7 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 13 3 -1.0</_>
        <_>
          9 11 13 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 9 3 -1.0</_>
        <_>
          8 11 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 9 4 -1.0</_>
        <_>
          15 7 3 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 18 2 -1.0</_>
        <_>
          12 0 9 1 2.0</_>
        <_>
          21 1 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 11 3 -1.0</_>
        <_>
          19 7 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 8 3 -1.0</_>
        <_>
          13 1 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 0 18 6 -1.0</_>
        <_>
          30 0 9 3 2.0</_>
        <_>
          39 3 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 2 12 9 -1.0</_>
        <_>
          35 2 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 3 12 6 -1.0</_>
        <_>
          30 3 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 6 8 -1.0</_>
        <_>
          6 2 3 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          39 0 9 12 -1.0</_>
        <_>
          42 0 3 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 6 1 2 -1.0</_>
        <_>
          35 7 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 7 10 3 -1.0</_>
        <_>
          34 7 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 8 7 -1.0</_>
        <_>
          22 0 4 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 24 9 -1.0</_>
        <_>
          27 2 12 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 5 1 4 -1.0</_>
        <_>
          35 7 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 7 6 -1.0</_>
        <_>
          2 6 7 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          39 1 6 7 -1.0</_>
        <_>
          41 1 2 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 6 6 4 -1.0</_>
        <_>
          38 6 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 18 2 -1.0</_>
        <_>
          7 6 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 2 8 12 -1.0</_>
        <_>
          44 2 4 12 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 26 4 -1.0</_>
        <_>
          6 12 26 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 19 6 -1.0</_>
        <_>
          6 2 19 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 18 1 -1.0</_>
        <_>
          15 7 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 5 2 -1.0</_>
        <_>
          19 4 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 6 7 2 -1.0</_>
        <_>
          34 7 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 9 3 -1.0</_>
        <_>
          14 11 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 12 1 -1.0</_>
        <_>
          19 8 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 3 8 7 -1.0</_>
        <_>
          42 3 4 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          39 0 9 12 -1.0</_>
        <_>
          39 4 9 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 9 9 -1.0</_>
        <_>
          23 5 3 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 5 2 6 -1.0</_>
        <_>
          35 7 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 5 2 -1.0</_>
        <_>
          11 3 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 9 2 -1.0</_>
        <_>
          18 11 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 10 2 -1.0</_>
        <_>
          5 4 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 4 9 -1.0</_>
        <_>
          5 1 2 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 12 6 -1.0</_>
        <_>
          18 5 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 26 3 -1.0</_>
        <_>
          15 5 26 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 14 6 -1.0</_>
        <_>
          22 0 7 3 2.0</_>
        <_>
          29 3 7 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 7 14 1 -1.0</_>
        <_>
          31 7 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 3 27 8 -1.0</_>
        <_>
          30 3 9 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 6 6 3 -1.0</_>
        <_>
          40 6 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 30 4 -1.0</_>
        <_>
          4 12 30 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 5 12 5 -1.0</_>
        <_>
          40 5 4 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 30 4 -1.0</_>
        <_>
          7 2 30 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 27 2 -1.0</_>
        <_>
          22 11 9 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 12 4 -1.0</_>
        <_>
          3 8 6 2 2.0</_>
        <_>
          9 10 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 2 9 6 -1.0</_>
        <_>
          41 2 3 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          42 3 6 2 -1.0</_>
        <_>
          45 3 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 12 9 -1.0</_>
        <_>
          17 5 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 5 8 4 -1.0</_>
        <_>
          35 7 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 12 7 -1.0</_>
        <_>
          16 4 4 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 3 15 7 -1.0</_>
        <_>
          35 3 5 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 14 6 -1.0</_>
        <_>
          7 10 14 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 6 10 8 -1.0</_>
        <_>
          20 6 5 4 2.0</_>
        <_>
          25 10 5 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 2 15 2 -1.0</_>
        <_>
          35 2 5 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 8 9 2 -1.0</_>
        <_>
          30 8 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 9 3 -1.0</_>
        <_>
          7 2 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 3 6 4 -1.0</_>
        <_>
          37 3 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 8 10 1 -1.0</_>
        <_>
          33 8 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 6 3 -1.0</_>
        <_>
          10 2 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 2 14 12 -1.0</_>
        <_>
          26 6 14 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 0 8 2 -1.0</_>
        <_>
          40 1 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 8 4 3 -1.0</_>
        <_>
          30 8 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 9 3 -1.0</_>
        <_>
          21 6 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 0 18 1 -1.0</_>
        <_>
          29 0 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 25 3 -1.0</_>
        <_>
          12 7 25 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 8 4 -1.0</_>
        <_>
          24 5 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 21 1 -1.0</_>
        <_>
          9 6 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 25 2 -1.0</_>
        <_>
          6 1 25 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 3 1 6 -1.0</_>
        <_>
          37 5 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 6 2 6 -1.0</_>
        <_>
          35 8 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 11 3 -1.0</_>
        <_>
          7 3 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 18 2 -1.0</_>
        <_>
          13 12 9 1 2.0</_>
        <_>
          22 13 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 2 4 5 -1.0</_>
        <_>
          42 2 2 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 7 6 1 -1.0</_>
        <_>
          39 7 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 42 4 -1.0</_>
        <_>
          17 5 14 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 12 14 -1.0</_>
        <_>
          13 0 4 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 10 2 -1.0</_>
        <_>
          19 8 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 2 2 -1.0</_>
        <_>
          8 3 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 10 8 -1.0</_>
        <_>
          20 1 5 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 4 16 1 -1.0</_>
        <_>
          38 4 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 4 9 1 -1.0</_>
        <_>
          29 4 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 7 6 4 -1.0</_>
        <_>
          36 9 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 2 14 5 -1.0</_>
        <_>
          32 2 7 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 5 9 -1.0</_>
        <_>
          19 6 5 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 7 12 5 -1.0</_>
        <_>
          38 7 4 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          39 3 8 10 -1.0</_>
        <_>
          43 3 4 10 2.0</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
