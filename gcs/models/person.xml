<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>8</height>
  <width>14</width>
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
  <stageNum>6</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.163658857e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -5.011106282e-02</internalNodes>
          <leafValues>
            6.577891111e-01 -1.885419041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -3.281564265e-02</internalNodes>
          <leafValues>
            6.558227539e-01 -2.025358975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 6.804585457e-02</internalNodes>
          <leafValues>
            1.381877959e-01 -8.059752584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 4.978082143e-03</internalNodes>
          <leafValues>
            -2.535903752e-01 4.916761518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 1.932619214e-01</internalNodes>
          <leafValues>
            -7.482614368e-02 8.572854400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 6.637556851e-02</internalNodes>
          <leafValues>
            1.014440060e-01 -7.853841782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -2.637623847e-01</internalNodes>
          <leafValues>
            8.097795248e-01 -7.170765102e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -6.474257261e-02</internalNodes>
          <leafValues>
            -5.567703843e-01 1.042905822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 9.771378711e-03</internalNodes>
          <leafValues>
            -1.218729466e-01 4.260690510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -6.816857494e-03</internalNodes>
          <leafValues>
            3.474329412e-01 -1.505185962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 5.387442932e-02</internalNodes>
          <leafValues>
            1.221745461e-01 -4.191064239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -3.502904251e-02</internalNodes>
          <leafValues>
            3.210198879e-01 -1.727408320e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -2.624530811e-03</internalNodes>
          <leafValues>
            3.472172022e-01 -1.733873188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -1.537855864e-01</internalNodes>
          <leafValues>
            4.137920141e-01 -9.318903834e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 9.357644618e-02</internalNodes>
          <leafValues>
            -1.556773782e-01 2.964014113e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -5.908275489e-03</internalNodes>
          <leafValues>
            3.571018875e-01 -1.394677311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -5.773320794e-02</internalNodes>
          <leafValues>
            3.191266954e-01 -1.706597805e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-1.163568258e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 17 2.971883491e-02</internalNodes>
          <leafValues>
            -1.092134863e-01 5.827450752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -2.437375113e-02</internalNodes>
          <leafValues>
            4.685094357e-01 -2.283131629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -2.592471242e-01</internalNodes>
          <leafValues>
            7.696500421e-01 -6.979617476e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 1.295247674e-01</internalNodes>
          <leafValues>
            -1.709653884e-01 4.712742865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -1.199236065e-01</internalNodes>
          <leafValues>
            3.603584766e-01 -1.639562398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 2.839625776e-01</internalNodes>
          <leafValues>
            -7.584126294e-02 5.629677176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 2.744891644e-01</internalNodes>
          <leafValues>
            -5.548038334e-02 8.006545305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 5.022379756e-02</internalNodes>
          <leafValues>
            -1.590609401e-01 3.581275344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 5.481306463e-03</internalNodes>
          <leafValues>
            -1.593764424e-01 3.762575388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -1.897378266e-02</internalNodes>
          <leafValues>
            -6.314283609e-01 9.166187793e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 1.198119819e-01</internalNodes>
          <leafValues>
            4.367372021e-02 -7.325372100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -9.952184744e-03</internalNodes>
          <leafValues>
            2.785920501e-01 -1.235165149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 5.164410174e-02</internalNodes>
          <leafValues>
            8.113136142e-02 -3.493081629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 4.464596510e-02</internalNodes>
          <leafValues>
            9.843282402e-02 -3.813857734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 5.236760527e-02</internalNodes>
          <leafValues>
            -1.035840958e-01 3.790871799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 1.110071912e-01</internalNodes>
          <leafValues>
            -1.389173120e-01 3.542349339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 3.713471070e-02</internalNodes>
          <leafValues>
            6.563590467e-02 -7.193361521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 8.898798376e-03</internalNodes>
          <leafValues>
            -1.409297436e-01 2.909331620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 8.036032319e-02</internalNodes>
          <leafValues>
            -1.049415916e-01 3.391084969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -2.844920382e-02</internalNodes>
          <leafValues>
            2.460194975e-01 -1.391221732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 4.577154759e-03</internalNodes>
          <leafValues>
            -1.353414059e-01 2.621614635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -4.438254982e-03</internalNodes>
          <leafValues>
            -4.771593511e-01 7.270537317e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -1.646577148e-03</internalNodes>
          <leafValues>
            2.433537692e-01 -1.518155783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -5.354572088e-03</internalNodes>
          <leafValues>
            -5.736948848e-01 6.220603734e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -4.619158432e-02</internalNodes>
          <leafValues>
            -3.008162975e-01 1.010102257e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -1.461912505e-02</internalNodes>
          <leafValues>
            2.415441573e-01 -1.270740628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 8.580721915e-03</internalNodes>
          <leafValues>
            5.043461174e-02 -6.718938351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -3.325799853e-02</internalNodes>
          <leafValues>
            2.984272540e-01 -1.125337481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 8.149452507e-03</internalNodes>
          <leafValues>
            4.798382521e-02 -6.763824224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 8.382710814e-02</internalNodes>
          <leafValues>
            4.468590394e-02 -5.261749029e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -1.736000925e-01</internalNodes>
          <leafValues>
            -5.640753508e-01 4.588828981e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -4.836730659e-02</internalNodes>
          <leafValues>
            3.305772543e-01 -9.184493124e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 3.312619030e-02</internalNodes>
          <leafValues>
            -9.306690842e-02 3.177572489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -6.114074029e-03</internalNodes>
          <leafValues>
            2.270398736e-01 -1.240244880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 2.219159305e-01</internalNodes>
          <leafValues>
            -6.938082725e-02 4.524759054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 1.674480364e-02</internalNodes>
          <leafValues>
            4.265420884e-02 -7.080803514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 2.783926204e-02</internalNodes>
          <leafValues>
            -1.260503680e-01 2.382850945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.373253763e-03</internalNodes>
          <leafValues>
            2.416299582e-01 -1.256235987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -5.912649445e-03</internalNodes>
          <leafValues>
            2.515031397e-01 -1.411519498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -2.478401735e-02</internalNodes>
          <leafValues>
            2.462403029e-01 -1.073480099e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.062743306e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 8.322441019e-03</internalNodes>
          <leafValues>
            -5.954912677e-02 5.570061207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -9.150609374e-03</internalNodes>
          <leafValues>
            4.510518014e-01 -1.555026472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 2.305842340e-01</internalNodes>
          <leafValues>
            -1.049595624e-01 8.846954107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 3.152638674e-02</internalNodes>
          <leafValues>
            -1.026816219e-01 4.350318313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -2.772763968e-01</internalNodes>
          <leafValues>
            8.342317343e-01 -9.358001500e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 3.787435591e-02</internalNodes>
          <leafValues>
            7.123913616e-02 -7.757430077e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 1.982802749e-01</internalNodes>
          <leafValues>
            -9.106554091e-02 4.945078194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 2.604477108e-01</internalNodes>
          <leafValues>
            -4.678123072e-02 6.583576798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -1.952258497e-01</internalNodes>
          <leafValues>
            3.437497914e-01 -9.438988566e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -6.964208093e-03</internalNodes>
          <leafValues>
            2.888365090e-01 -1.397675127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -3.878464550e-02</internalNodes>
          <leafValues>
            3.272391260e-01 -1.308386028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 2.120419592e-02</internalNodes>
          <leafValues>
            -9.302420169e-02 3.397681713e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -1.361270994e-02</internalNodes>
          <leafValues>
            3.458556831e-01 -8.232334256e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 1.253517419e-01</internalNodes>
          <leafValues>
            3.020071611e-02 -7.676748037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -2.723664045e-02</internalNodes>
          <leafValues>
            -2.343580276e-01 1.169568524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 8.735014200e-01</internalNodes>
          <leafValues>
            4.256292805e-02 -8.759433031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 3.027101979e-02</internalNodes>
          <leafValues>
            6.824654341e-02 -3.202446997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -4.861317109e-03</internalNodes>
          <leafValues>
            1.940919161e-01 -1.437295973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -6.715339608e-03</internalNodes>
          <leafValues>
            -5.939904451e-01 5.266328901e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 5.841574818e-02</internalNodes>
          <leafValues>
            4.103793204e-02 -4.919307232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 3.618021961e-03</internalNodes>
          <leafValues>
            6.548909098e-02 -3.559137881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 3.492000327e-02</internalNodes>
          <leafValues>
            -7.715662569e-02 3.045358658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 1.544485334e-02</internalNodes>
          <leafValues>
            -8.277442306e-02 2.885392308e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -3.108764999e-02</internalNodes>
          <leafValues>
            2.286155671e-01 -1.598206908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -6.568558514e-03</internalNodes>
          <leafValues>
            2.554504871e-01 -9.787365794e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -1.859016418e-01</internalNodes>
          <leafValues>
            2.662975788e-01 -1.063882634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 3.734922037e-03</internalNodes>
          <leafValues>
            6.745961308e-02 -3.758049309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -4.320511594e-03</internalNodes>
          <leafValues>
            2.593197227e-01 -8.677355200e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -4.167451523e-03</internalNodes>
          <leafValues>
            -3.775733709e-01 6.325946748e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 7.507644594e-02</internalNodes>
          <leafValues>
            3.245461732e-02 -6.414169073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 5.070706457e-02</internalNodes>
          <leafValues>
            6.464418769e-02 -3.300776184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -3.449843265e-03</internalNodes>
          <leafValues>
            -4.079972208e-01 5.744186416e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 6.436476484e-03</internalNodes>
          <leafValues>
            4.611974210e-02 -4.594998956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -4.531164169e-01</internalNodes>
          <leafValues>
            -8.643245101e-01 2.147180960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 2.035729587e-02</internalNodes>
          <leafValues>
            5.170590058e-02 -3.761592209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 1.231070794e-02</internalNodes>
          <leafValues>
            2.535131201e-02 -7.264816761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 1.420509256e-02</internalNodes>
          <leafValues>
            -8.395905048e-02 2.469754666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -2.840330591e-03</internalNodes>
          <leafValues>
            2.059912533e-01 -1.474303305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 7.095034234e-03</internalNodes>
          <leafValues>
            4.021004215e-02 -5.798410773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 8.468101732e-03</internalNodes>
          <leafValues>
            3.540475667e-02 -5.284687877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 6.405770779e-03</internalNodes>
          <leafValues>
            -1.140649095e-01 2.103634030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 1.816028357e-02</internalNodes>
          <leafValues>
            -8.686035872e-02 2.350630909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 3.196937591e-02</internalNodes>
          <leafValues>
            -1.041553169e-01 2.402615100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -4.414899740e-03</internalNodes>
          <leafValues>
            1.915528327e-01 -1.571626961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 9.378485382e-03</internalNodes>
          <leafValues>
            3.276783228e-02 -6.518747211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -2.373349387e-03</internalNodes>
          <leafValues>
            1.809983402e-01 -1.149005294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 1.329295151e-02</internalNodes>
          <leafValues>
            -9.646049887e-02 2.342440337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -1.510883775e-02</internalNodes>
          <leafValues>
            2.458945364e-01 -9.704499692e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 9.154045023e-03</internalNodes>
          <leafValues>
            3.492802382e-02 -6.114314795e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>66</maxWeakCount>
      <stageThreshold>-9.332979918e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 93 -1.630378067e-01</internalNodes>
          <leafValues>
            5.373016000e-01 8.664735407e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -2.257946730e-01</internalNodes>
          <leafValues>
            7.964187860e-01 -3.992257267e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -9.073941037e-03</internalNodes>
          <leafValues>
            2.835287154e-01 -2.471583188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 2.763891518e-01</internalNodes>
          <leafValues>
            -2.547691949e-02 7.650703788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 1.593833324e-03</internalNodes>
          <leafValues>
            -1.614364237e-01 3.628831506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -4.106794298e-02</internalNodes>
          <leafValues>
            2.566379011e-01 -1.332362890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 7.494918071e-03</internalNodes>
          <leafValues>
            -1.637008786e-01 2.786652446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -5.529818311e-02</internalNodes>
          <leafValues>
            -3.564148843e-01 8.991200477e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -1.613364369e-02</internalNodes>
          <leafValues>
            3.016427159e-01 -1.317328662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 1.680986881e-01</internalNodes>
          <leafValues>
            -5.914976448e-02 4.382484257e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -6.575295329e-02</internalNodes>
          <leafValues>
            2.240983248e-01 -1.285113990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -9.194761515e-03</internalNodes>
          <leafValues>
            3.594378233e-01 -9.967770427e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 4.571488127e-03</internalNodes>
          <leafValues>
            5.721108988e-02 -6.332262754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -1.490211673e-02</internalNodes>
          <leafValues>
            2.591407299e-01 -1.060305312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -4.635986686e-02</internalNodes>
          <leafValues>
            -3.566021323e-01 8.456867188e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -3.180377185e-02</internalNodes>
          <leafValues>
            2.320964783e-01 -1.156488657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -1.218810827e-01</internalNodes>
          <leafValues>
            3.772998750e-01 -1.016682163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 1.124703661e-01</internalNodes>
          <leafValues>
            3.106042743e-02 -7.200016379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 3.198514879e-02</internalNodes>
          <leafValues>
            3.760849312e-02 -5.769491196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 1.229016855e-02</internalNodes>
          <leafValues>
            6.620932370e-02 -3.252815306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -1.437463798e-02</internalNodes>
          <leafValues>
            -5.825669169e-01 3.951939195e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 2.262944877e-01</internalNodes>
          <leafValues>
            -5.820114538e-02 4.392556846e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -8.138530888e-03</internalNodes>
          <leafValues>
            2.474210858e-01 -9.253820032e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -5.377753638e-03</internalNodes>
          <leafValues>
            -5.064302683e-01 5.200559646e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -3.949048370e-02</internalNodes>
          <leafValues>
            2.849968672e-01 -8.811775595e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 3.532627225e-02</internalNodes>
          <leafValues>
            -1.055194512e-01 2.873854339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 6.762515008e-02</internalNodes>
          <leafValues>
            7.953406125e-02 -3.046829998e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -3.096593078e-03</internalNodes>
          <leafValues>
            1.991932839e-01 -1.243241355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 1.999440603e-02</internalNodes>
          <leafValues>
            -9.112215042e-02 2.546953559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 1.446949132e-02</internalNodes>
          <leafValues>
            -9.623592347e-02 2.497613877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 4.518258572e-02</internalNodes>
          <leafValues>
            -7.758753747e-02 2.959120572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -4.412285984e-02</internalNodes>
          <leafValues>
            2.091767937e-01 -1.314269155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 1.989811510e-01</internalNodes>
          <leafValues>
            -4.610448703e-02 4.754025936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -1.681967825e-02</internalNodes>
          <leafValues>
            2.287625074e-01 -9.083822370e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 8.721848577e-02</internalNodes>
          <leafValues>
            2.960696444e-02 -7.352158427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 1.047684066e-02</internalNodes>
          <leafValues>
            -1.220894456e-01 1.613653898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 3.981517851e-01</internalNodes>
          <leafValues>
            -6.153013557e-02 3.959379792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -3.594702343e-03</internalNodes>
          <leafValues>
            2.141121179e-01 -1.098272651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -4.275813699e-03</internalNodes>
          <leafValues>
            2.021197230e-01 -1.057083085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -1.853525788e-01</internalNodes>
          <leafValues>
            2.273474038e-01 -9.405598789e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -8.399790153e-03</internalNodes>
          <leafValues>
            2.505775988e-01 -1.052676886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -5.597458780e-02</internalNodes>
          <leafValues>
            -5.769796371e-01 4.294268042e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -2.459520102e-02</internalNodes>
          <leafValues>
            -2.607095540e-01 7.183654606e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -1.356383436e-03</internalNodes>
          <leafValues>
            1.854701489e-01 -1.241195425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -2.565015107e-02</internalNodes>
          <leafValues>
            2.290928811e-01 -1.019628271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -6.446341053e-03</internalNodes>
          <leafValues>
            -4.920378327e-01 4.452849552e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 1.100356784e-02</internalNodes>
          <leafValues>
            2.234533802e-02 -7.778307199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -1.796777174e-02</internalNodes>
          <leafValues>
            1.871176809e-01 -1.143963709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 2.752594650e-03</internalNodes>
          <leafValues>
            -5.974099785e-02 3.897248805e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -3.523401916e-03</internalNodes>
          <leafValues>
            1.722669452e-01 -1.487346292e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 1.905246451e-02</internalNodes>
          <leafValues>
            3.946883976e-02 -5.722845197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -5.844152533e-03</internalNodes>
          <leafValues>
            -4.522663653e-01 4.119822383e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -9.809634089e-02</internalNodes>
          <leafValues>
            -2.224813700e-01 8.381634206e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 8.135283366e-03</internalNodes>
          <leafValues>
            -9.326481074e-02 2.308595031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.274130680e-02</internalNodes>
          <leafValues>
            1.695579439e-01 -1.370720714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 9.995652735e-02</internalNodes>
          <leafValues>
            -6.777299196e-02 2.983716428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 2.814704366e-02</internalNodes>
          <leafValues>
            4.558306187e-02 -4.590164125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 4.316185415e-02</internalNodes>
          <leafValues>
            -9.569267929e-02 1.889074445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -1.528143585e-01</internalNodes>
          <leafValues>
            7.198457122e-01 -2.482728474e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.405396126e-02</internalNodes>
          <leafValues>
            -5.566734076e-01 3.659022227e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -2.148143053e-01</internalNodes>
          <leafValues>
            3.204794824e-01 -5.698273331e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 5.425989628e-03</internalNodes>
          <leafValues>
            3.889398649e-02 -4.094827771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -3.386908770e-01</internalNodes>
          <leafValues>
            7.481433749e-01 -2.559654601e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -6.904989481e-03</internalNodes>
          <leafValues>
            2.922569513e-01 -4.763960838e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 9.329477325e-03</internalNodes>
          <leafValues>
            6.316228211e-02 -2.505199313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 9.486004710e-02</internalNodes>
          <leafValues>
            -9.122087806e-02 1.736253053e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>74</maxWeakCount>
      <stageThreshold>-5.700264573e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 148 1.057425976e+00</internalNodes>
          <leafValues>
            5.840286016e-01 -6.438356042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -3.177682459e-01</internalNodes>
          <leafValues>
            5.635576844e-01 -2.508436516e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 2.333550602e-01</internalNodes>
          <leafValues>
            -6.272855401e-02 8.276661634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 9.519118816e-03</internalNodes>
          <leafValues>
            -2.326668799e-01 2.495837808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -2.851457894e-01</internalNodes>
          <leafValues>
            7.208269835e-01 -1.867158897e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -8.723148145e-03</internalNodes>
          <leafValues>
            2.725526690e-01 -1.986924112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -2.077249624e-02</internalNodes>
          <leafValues>
            -2.771519721e-01 1.270474494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 1.482408680e-02</internalNodes>
          <leafValues>
            6.710758805e-02 -3.832398355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -2.842321061e-03</internalNodes>
          <leafValues>
            1.965586394e-01 -1.470279247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -5.713728257e-03</internalNodes>
          <leafValues>
            2.320231050e-01 -1.341488808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -1.084963977e-02</internalNodes>
          <leafValues>
            2.857209742e-01 -1.194855198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 1.629092693e-01</internalNodes>
          <leafValues>
            -6.665716320e-02 4.638507962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 1.742395163e-01</internalNodes>
          <leafValues>
            -2.958943695e-02 8.037175536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 6.411848217e-02</internalNodes>
          <leafValues>
            -2.658702806e-02 7.577297688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -6.373548880e-03</internalNodes>
          <leafValues>
            2.608519495e-01 -9.025477618e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -5.510857329e-03</internalNodes>
          <leafValues>
            1.831089258e-01 -1.299469173e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 5.656518042e-03</internalNodes>
          <leafValues>
            4.706052691e-02 -5.275995731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -3.665801603e-03</internalNodes>
          <leafValues>
            -4.420179725e-01 6.010527164e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 1.383336447e-02</internalNodes>
          <leafValues>
            3.877003118e-02 -5.299286246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 2.897774428e-02</internalNodes>
          <leafValues>
            -9.320219606e-02 2.617040873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -2.939928323e-02</internalNodes>
          <leafValues>
            2.749372721e-01 -1.033723801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 1.107918397e-01</internalNodes>
          <leafValues>
            -2.797615156e-02 7.247921228e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 2.335626259e-02</internalNodes>
          <leafValues>
            -9.955351055e-02 2.158594131e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -1.219468471e-02</internalNodes>
          <leafValues>
            2.247088104e-01 -1.037390679e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -3.646689467e-03</internalNodes>
          <leafValues>
            -3.012136519e-01 7.997591794e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -6.744372845e-02</internalNodes>
          <leafValues>
            2.840379775e-01 -7.870714366e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 1.869184524e-02</internalNodes>
          <leafValues>
            3.434222937e-02 -7.012093067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 1.771836728e-02</internalNodes>
          <leafValues>
            -9.620828927e-02 2.374351621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 3.697634041e-01</internalNodes>
          <leafValues>
            -2.739997581e-02 7.605342269e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -7.315712981e-03</internalNodes>
          <leafValues>
            1.691461802e-01 -1.277807802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -7.661070209e-03</internalNodes>
          <leafValues>
            2.323056608e-01 -9.586391598e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -1.790514030e-02</internalNodes>
          <leafValues>
            -6.659576893e-01 3.661173955e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -4.572122917e-02</internalNodes>
          <leafValues>
            -3.512958288e-01 5.607736856e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 1.498193853e-02</internalNodes>
          <leafValues>
            9.434213489e-02 -2.098929286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -1.498209126e-02</internalNodes>
          <leafValues>
            -2.840362787e-01 7.655134052e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -2.631231770e-02</internalNodes>
          <leafValues>
            -7.435064912e-01 2.537125722e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 3.735113144e-02</internalNodes>
          <leafValues>
            6.822324544e-02 -2.784306109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 1.540277526e-02</internalNodes>
          <leafValues>
            -9.502287954e-02 2.250563353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 5.408069119e-03</internalNodes>
          <leafValues>
            -1.142190993e-01 1.976194382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -3.656419925e-03</internalNodes>
          <leafValues>
            3.401939571e-01 -8.355513960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -3.179856390e-02</internalNodes>
          <leafValues>
            1.892097741e-01 -1.201137155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 1.871642098e-02</internalNodes>
          <leafValues>
            3.144760057e-02 -7.092286944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -1.387879951e-03</internalNodes>
          <leafValues>
            1.425370276e-01 -1.438868493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 3.216672456e-03</internalNodes>
          <leafValues>
            -8.066277951e-02 2.727094889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -3.463909775e-02</internalNodes>
          <leafValues>
            2.338547409e-01 -9.557531029e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -9.737085551e-03</internalNodes>
          <leafValues>
            -2.435895652e-01 9.340895712e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 1.000256985e-01</internalNodes>
          <leafValues>
            3.669791296e-02 -5.262291431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 5.284870975e-03</internalNodes>
          <leafValues>
            -1.282539368e-01 1.707033217e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 6.307905912e-02</internalNodes>
          <leafValues>
            -7.113982737e-02 2.980985343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -1.719559543e-02</internalNodes>
          <leafValues>
            1.664316952e-01 -1.387571543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 3.531704098e-02</internalNodes>
          <leafValues>
            3.399222717e-02 -5.779719949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -3.389098216e-03</internalNodes>
          <leafValues>
            -3.194938302e-01 5.828151852e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 1.373587102e-01</internalNodes>
          <leafValues>
            2.274230868e-02 -8.114457130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 3.721981049e-01</internalNodes>
          <leafValues>
            -2.939324267e-02 7.547975183e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 1.130609959e-01</internalNodes>
          <leafValues>
            -6.293199956e-02 2.962633669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -2.244324386e-01</internalNodes>
          <leafValues>
            3.121611476e-01 -5.836907402e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 1.211102679e-02</internalNodes>
          <leafValues>
            -1.076669991e-01 2.090418935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 2.119090259e-01</internalNodes>
          <leafValues>
            3.753147647e-02 -6.048046350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -3.469399177e-03</internalNodes>
          <leafValues>
            -3.812014163e-01 4.250733182e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -1.488057896e-03</internalNodes>
          <leafValues>
            1.464822739e-01 -1.276011318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -9.708424099e-03</internalNodes>
          <leafValues>
            1.400554329e-01 -1.305966824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -9.780043736e-03</internalNodes>
          <leafValues>
            2.477526069e-01 -8.813361824e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -3.411513567e-02</internalNodes>
          <leafValues>
            2.008423805e-01 -1.220247597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 1.421131426e-03</internalNodes>
          <leafValues>
            -1.195786223e-01 2.105010599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -9.904310107e-03</internalNodes>
          <leafValues>
            1.452323049e-01 -1.311799288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -3.269226849e-02</internalNodes>
          <leafValues>
            1.705602556e-01 -1.329579055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 2.856909856e-02</internalNodes>
          <leafValues>
            -9.799664468e-02 2.016937882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -6.765668280e-03</internalNodes>
          <leafValues>
            -5.463010669e-01 4.119056463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 5.150064360e-03</internalNodes>
          <leafValues>
            -1.273424327e-01 1.475375891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -1.061737761e-01</internalNodes>
          <leafValues>
            -2.269862741e-01 9.427872300e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -3.538630009e-01</internalNodes>
          <leafValues>
            -9.125669003e-01 1.818699017e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 3.661139868e-03</internalNodes>
          <leafValues>
            3.236619011e-02 -4.846878946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 8.286707103e-03</internalNodes>
          <leafValues>
            3.083225898e-02 -5.801251531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 1.151145063e-02</internalNodes>
          <leafValues>
            -8.932948112e-02 2.534198463e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>81</maxWeakCount>
      <stageThreshold>-2.315534502e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 207 -8.099527359e-01</internalNodes>
          <leafValues>
            -5.652173758e-01 7.680903077e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 2.652680874e-01</internalNodes>
          <leafValues>
            1.782072783e-01 8.107528090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -6.490744650e-02</internalNodes>
          <leafValues>
            3.471959233e-01 -2.121323943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -9.943887591e-03</internalNodes>
          <leafValues>
            2.736518085e-01 -9.444124252e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 9.845735878e-02</internalNodes>
          <leafValues>
            -1.355326474e-01 4.147733450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -1.671727747e-02</internalNodes>
          <leafValues>
            2.890673876e-01 -1.447975636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -2.374221385e-01</internalNodes>
          <leafValues>
            7.748886943e-01 -3.055437095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -2.587018069e-03</internalNodes>
          <leafValues>
            -3.526795208e-01 7.711064070e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -9.364096448e-03</internalNodes>
          <leafValues>
            3.021639287e-01 -8.798209578e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -2.165311873e-01</internalNodes>
          <leafValues>
            3.051976860e-01 -1.479307264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 8.091246709e-03</internalNodes>
          <leafValues>
            4.698940367e-02 -6.514053345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 1.789461449e-02</internalNodes>
          <leafValues>
            7.966371626e-02 -3.322754502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 2.216102183e-02</internalNodes>
          <leafValues>
            9.539856762e-02 -2.815544307e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -7.505737245e-03</internalNodes>
          <leafValues>
            3.042450845e-01 -9.725477546e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 2.799892426e-01</internalNodes>
          <leafValues>
            -3.423645347e-02 7.305698395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -4.023784772e-03</internalNodes>
          <leafValues>
            -4.289548397e-01 6.953474134e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 3.446447253e-01</internalNodes>
          <leafValues>
            -5.024404451e-02 5.407665372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 1.149709895e-02</internalNodes>
          <leafValues>
            -1.046675891e-01 2.207605988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 2.231702209e-01</internalNodes>
          <leafValues>
            -6.159508973e-02 5.269441009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 5.034922622e-03</internalNodes>
          <leafValues>
            -9.153121710e-02 2.770157158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -2.530498896e-03</internalNodes>
          <leafValues>
            1.671808064e-01 -1.577277929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 2.044516429e-02</internalNodes>
          <leafValues>
            6.003835797e-02 -4.887767732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -7.993152365e-03</internalNodes>
          <leafValues>
            2.214913964e-01 -1.082744375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -1.485252101e-02</internalNodes>
          <leafValues>
            3.022173643e-01 -1.008427739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 1.882138252e-01</internalNodes>
          <leafValues>
            -4.847370461e-02 6.045836806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 3.197752237e-01</internalNodes>
          <leafValues>
            -2.548200078e-02 7.924620509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 1.902914047e-02</internalNodes>
          <leafValues>
            -1.305193305e-01 1.980561167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -4.429014772e-02</internalNodes>
          <leafValues>
            3.106363118e-01 -9.696567804e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -4.454800785e-01</internalNodes>
          <leafValues>
            6.941053271e-01 -3.085343540e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -6.261192728e-03</internalNodes>
          <leafValues>
            -5.369390845e-01 4.590769112e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -6.599633396e-02</internalNodes>
          <leafValues>
            -5.264287591e-01 4.063754529e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -5.546091124e-03</internalNodes>
          <leafValues>
            1.845747381e-01 -1.270861924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -8.694316149e-01</internalNodes>
          <leafValues>
            -7.762631178e-01 2.786568739e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -3.554109484e-03</internalNodes>
          <leafValues>
            1.997691542e-01 -1.144964993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -1.706847548e-02</internalNodes>
          <leafValues>
            2.319384664e-01 -1.144543812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 -4.589634482e-03</internalNodes>
          <leafValues>
            2.420215309e-01 -8.599480987e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 2.038384974e-01</internalNodes>
          <leafValues>
            4.430560023e-02 -5.328391194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -4.589796998e-03</internalNodes>
          <leafValues>
            -3.669039309e-01 6.316102296e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 3.064334765e-02</internalNodes>
          <leafValues>
            2.528111078e-02 -7.437395453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 1.397306621e-01</internalNodes>
          <leafValues>
            2.017607167e-02 -8.338682055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 9.621983394e-03</internalNodes>
          <leafValues>
            -1.130831242e-01 1.734323949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 4.211316705e-01</internalNodes>
          <leafValues>
            -3.849210590e-02 5.866629481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -1.257549273e-03</internalNodes>
          <leafValues>
            1.249362752e-01 -1.689426750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 6.546410266e-03</internalNodes>
          <leafValues>
            6.319820136e-02 -3.144846261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -4.178080708e-03</internalNodes>
          <leafValues>
            2.103031576e-01 -1.050883159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -8.464137092e-03</internalNodes>
          <leafValues>
            1.847015172e-01 -1.448628306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -5.515480880e-03</internalNodes>
          <leafValues>
            2.186661959e-01 -9.480460733e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -2.052512020e-03</internalNodes>
          <leafValues>
            -2.742521167e-01 8.449342102e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -6.969937682e-02</internalNodes>
          <leafValues>
            -7.696338892e-01 2.648431063e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -3.865788132e-02</internalNodes>
          <leafValues>
            -6.633044481e-01 2.860564180e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 2.928208411e-01</internalNodes>
          <leafValues>
            -4.878812656e-02 5.024554133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -4.569277912e-02</internalNodes>
          <leafValues>
            -8.086232543e-01 3.192120045e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 -2.985095605e-02</internalNodes>
          <leafValues>
            1.914312989e-01 -1.134829000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 2.088892907e-01</internalNodes>
          <leafValues>
            -2.307300270e-02 9.487357736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 6.129574031e-04</internalNodes>
          <leafValues>
            -1.032905132e-01 1.779862344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -6.948689222e-01</internalNodes>
          <leafValues>
            -6.907088757e-01 2.973024547e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 1.394540220e-01</internalNodes>
          <leafValues>
            -5.837750435e-02 3.807093203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 1.150036789e-02</internalNodes>
          <leafValues>
            -1.417976469e-01 1.736009866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -5.252932198e-03</internalNodes>
          <leafValues>
            1.784557104e-01 -1.289175153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -5.204317719e-02</internalNodes>
          <leafValues>
            5.635259748e-01 -3.944060206e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 2.380107529e-03</internalNodes>
          <leafValues>
            8.651901782e-02 -2.327544391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -7.646903396e-02</internalNodes>
          <leafValues>
            -2.480051666e-01 7.725156099e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 3.961716779e-03</internalNodes>
          <leafValues>
            -1.230405420e-01 2.014412433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -4.734192975e-03</internalNodes>
          <leafValues>
            2.556186914e-01 -9.606578201e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -1.835991442e-02</internalNodes>
          <leafValues>
            2.247799486e-01 -1.141564921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -3.278095648e-02</internalNodes>
          <leafValues>
            2.872639000e-01 -7.236151397e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 1.082792878e-02</internalNodes>
          <leafValues>
            5.314684659e-02 -3.969780505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 4.443784803e-02</internalNodes>
          <leafValues>
            2.588009648e-02 -6.968418360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -1.116893440e-02</internalNodes>
          <leafValues>
            1.815173775e-01 -1.136951596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 2.404248342e-03</internalNodes>
          <leafValues>
            8.478025347e-02 -2.282913476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 5.942688137e-02</internalNodes>
          <leafValues>
            -6.351134926e-02 3.117959201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -1.201610174e-02</internalNodes>
          <leafValues>
            2.213937640e-01 -1.008565947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 4.378100336e-01</internalNodes>
          <leafValues>
            -8.367585391e-02 2.603553236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -2.355693374e-03</internalNodes>
          <leafValues>
            1.718805581e-01 -1.212526560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 1.133523975e-02</internalNodes>
          <leafValues>
            -1.082704887e-01 1.894981563e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 2.853412181e-02</internalNodes>
          <leafValues>
            -9.940501302e-02 2.016470730e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -6.503417343e-02</internalNodes>
          <leafValues>
            -7.495214939e-01 2.818284556e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 8.050200995e-04</internalNodes>
          <leafValues>
            -1.242102012e-01 1.601618826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 4.802715965e-03</internalNodes>
          <leafValues>
            3.019012511e-02 -6.457425356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 5.432840437e-03</internalNodes>
          <leafValues>
            -3.982771561e-02 4.971998632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -2.501680050e-03</internalNodes>
          <leafValues>
            1.569170356e-01 -1.185588539e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          4 0 9 4 -1.0</_>
        <_>
          4 2 9 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 2 -1.0</_>
        <_>
          2 3 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 2 6 -1.0</_>
        <_>
          12 4 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 2 2 -1.0</_>
        <_>
          12 3 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 8 2 -1.0</_>
        <_>
          7 3 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 6 -1.0</_>
        <_>
          0 4 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 10 2 -1.0</_>
        <_>
          7 3 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 2 6 -1.0</_>
        <_>
          12 5 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 2 2 -1.0</_>
        <_>
          10 3 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 3 5 -1.0</_>
        <_>
          12 2 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 10 1 -1.0</_>
        <_>
          8 7 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 6 4 -1.0</_>
        <_>
          4 3 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 3 3 -1.0</_>
        <_>
          1 3 1 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 7 6 -1.0</_>
        <_>
          4 4 7 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 13 6 -1.0</_>
        <_>
          1 3 13 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 2 -1.0</_>
        <_>
          2 3 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 7 -1.0</_>
        <_>
          7 0 2 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 4 3 -1.0</_>
        <_>
          12 3 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 3 -1.0</_>
        <_>
          2 3 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 4 -1.0</_>
        <_>
          0 2 14 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 9 6 -1.0</_>
        <_>
          5 1 3 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 3 4 -1.0</_>
        <_>
          7 6 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 2 2 -1.0</_>
        <_>
          3 3 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 3 2 -1.0</_>
        <_>
          11 7 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 12 1 -1.0</_>
        <_>
          5 7 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 3 3 -1.0</_>
        <_>
          4 2 1 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 1 8 -1.0</_>
        <_>
          1 4 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 13 2 -1.0</_>
        <_>
          0 4 13 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 10 6 -1.0</_>
        <_>
          1 2 10 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 1 6 -1.0</_>
        <_>
          13 3 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 2 3 -1.0</_>
        <_>
          10 3 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 6 7 -1.0</_>
        <_>
          7 1 2 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 6 5 -1.0</_>
        <_>
          6 2 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 2 4 -1.0</_>
        <_>
          13 3 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 1 3 -1.0</_>
        <_>
          0 6 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 2 -1.0</_>
        <_>
          1 2 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 1 2 -1.0</_>
        <_>
          0 7 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 8 2 -1.0</_>
        <_>
          2 6 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 1 3 -1.0</_>
        <_>
          13 5 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 13 3 -1.0</_>
        <_>
          1 4 13 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 3 -1.0</_>
        <_>
          0 2 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 1 -1.0</_>
        <_>
          4 0 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 3 6 -1.0</_>
        <_>
          10 4 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 12 3 -1.0</_>
        <_>
          1 4 12 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 3 3 -1.0</_>
        <_>
          9 3 1 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 10 2 -1.0</_>
        <_>
          8 3 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 2 3 -1.0</_>
        <_>
          0 6 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 13 2 -1.0</_>
        <_>
          0 5 13 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 2 1 -1.0</_>
        <_>
          11 3 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 2 2 -1.0</_>
        <_>
          7 3 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 1 6 -1.0</_>
        <_>
          5 3 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 7 2 -1.0</_>
        <_>
          4 6 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 6 -1.0</_>
        <_>
          0 3 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 6 6 -1.0</_>
        <_>
          3 3 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 12 6 -1.0</_>
        <_>
          1 2 12 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 3 5 -1.0</_>
        <_>
          1 2 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 12 2 -1.0</_>
        <_>
          2 4 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 2 5 -1.0</_>
        <_>
          5 1 1 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 2 3 -1.0</_>
        <_>
          5 3 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 6 -1.0</_>
        <_>
          11 2 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 12 1 -1.0</_>
        <_>
          6 7 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 13 6 -1.0</_>
        <_>
          1 5 13 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 8 1 -1.0</_>
        <_>
          6 7 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 3 3 -1.0</_>
        <_>
          3 3 1 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 1 2 -1.0</_>
        <_>
          13 6 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 1 -1.0</_>
        <_>
          3 0 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 3 -1.0</_>
        <_>
          0 1 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 10 3 -1.0</_>
        <_>
          0 5 10 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 2 3 -1.0</_>
        <_>
          7 3 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 6 4 -1.0</_>
        <_>
          8 3 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 3 4 -1.0</_>
        <_>
          12 2 1 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 12 6 -1.0</_>
        <_>
          0 4 12 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 1 3 -1.0</_>
        <_>
          13 6 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 2 1 -1.0</_>
        <_>
          10 4 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 3 1 -1.0</_>
        <_>
          11 7 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 9 1 -1.0</_>
        <_>
          6 0 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 8 1 -1.0</_>
        <_>
          9 0 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 1 2 -1.0</_>
        <_>
          13 7 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 14 4 -1.0</_>
        <_>
          0 4 14 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 1 -1.0</_>
        <_>
          2 7 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 3 1 -1.0</_>
        <_>
          5 7 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 4 -1.0</_>
        <_>
          0 0 2 2 2.0</_>
        <_>
          2 2 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 2 2 -1.0</_>
        <_>
          2 2 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 3 1 -1.0</_>
        <_>
          1 0 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 1 2 -1.0</_>
        <_>
          13 3 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 2 2 -1.0</_>
        <_>
          11 3 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 10 3 -1.0</_>
        <_>
          2 3 10 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 11 2 -1.0</_>
        <_>
          3 4 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 1 4 -1.0</_>
        <_>
          7 3 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 1 3 -1.0</_>
        <_>
          0 4 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 3 2 -1.0</_>
        <_>
          11 4 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 2 4 -1.0</_>
        <_>
          8 2 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 2 4 -1.0</_>
        <_>
          8 1 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 12 6 -1.0</_>
        <_>
          1 3 12 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 1 -1.0</_>
        <_>
          2 4 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 2 1 -1.0</_>
        <_>
          2 4 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 3 -1.0</_>
        <_>
          2 2 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 2 3 -1.0</_>
        <_>
          12 2 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 12 1 -1.0</_>
        <_>
          4 7 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 3 6 -1.0</_>
        <_>
          5 2 1 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 11 6 -1.0</_>
        <_>
          2 2 11 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 4 -1.0</_>
        <_>
          6 2 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 2 3 -1.0</_>
        <_>
          12 3 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 2 -1.0</_>
        <_>
          0 0 1 1 2.0</_>
        <_>
          1 1 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 6 2 -1.0</_>
        <_>
          10 3 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 12 4 -1.0</_>
        <_>
          2 4 6 2 2.0</_>
        <_>
          8 6 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 12 1 -1.0</_>
        <_>
          6 0 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 6 -1.0</_>
        <_>
          0 2 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 1 6 -1.0</_>
        <_>
          13 2 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 2 2 -1.0</_>
        <_>
          11 7 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 8 6 -1.0</_>
        <_>
          5 3 8 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 2 2 -1.0</_>
        <_>
          4 3 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 1 2 -1.0</_>
        <_>
          1 7 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 9 2 -1.0</_>
        <_>
          3 4 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 11 2 -1.0</_>
        <_>
          0 4 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 8 -1.0</_>
        <_>
          0 4 2 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 3 2 -1.0</_>
        <_>
          2 3 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 8 2 -1.0</_>
        <_>
          2 5 4 1 2.0</_>
        <_>
          6 6 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 4 1 -1.0</_>
        <_>
          6 3 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 9 2 -1.0</_>
        <_>
          0 5 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 4 6 -1.0</_>
        <_>
          7 2 2 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 8 2 -1.0</_>
        <_>
          8 3 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 7 2 -1.0</_>
        <_>
          1 5 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 9 1 -1.0</_>
        <_>
          4 0 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 2 7 -1.0</_>
        <_>
          11 1 1 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 12 5 -1.0</_>
        <_>
          5 1 4 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 2 1 -1.0</_>
        <_>
          3 3 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 6 -1.0</_>
        <_>
          12 0 1 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 11 6 -1.0</_>
        <_>
          1 4 11 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 4 3 -1.0</_>
        <_>
          2 1 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 3 -1.0</_>
        <_>
          3 1 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 8 -1.0</_>
        <_>
          0 4 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 2 -1.0</_>
        <_>
          0 3 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 1 3 -1.0</_>
        <_>
          13 1 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 7 2 -1.0</_>
        <_>
          5 1 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 2 1 -1.0</_>
        <_>
          1 3 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 7 -1.0</_>
        <_>
          1 0 1 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 2 -1.0</_>
        <_>
          0 6 2 1 2.0</_>
        <_>
          2 7 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 12 2 -1.0</_>
        <_>
          6 6 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 10 1 -1.0</_>
        <_>
          7 3 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 6 1 -1.0</_>
        <_>
          7 7 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 11 6 -1.0</_>
        <_>
          2 3 11 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 10 1 -1.0</_>
        <_>
          5 4 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 8 4 -1.0</_>
        <_>
          3 3 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 12 2 -1.0</_>
        <_>
          7 3 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 2 3 -1.0</_>
        <_>
          13 3 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 4 -1.0</_>
        <_>
          0 2 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 13 4 -1.0</_>
        <_>
          0 4 13 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 8 -1.0</_>
        <_>
          0 4 14 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 9 6 -1.0</_>
        <_>
          3 3 9 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 2 8 -1.0</_>
        <_>
          12 0 1 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 4 -1.0</_>
        <_>
          2 3 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 8 1 -1.0</_>
        <_>
          4 7 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 3 2 -1.0</_>
        <_>
          2 2 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 3 2 -1.0</_>
        <_>
          4 3 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 2 4 -1.0</_>
        <_>
          5 2 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 6 -1.0</_>
        <_>
          5 2 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 12 1 -1.0</_>
        <_>
          8 3 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 6 1 -1.0</_>
        <_>
          4 4 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 3 3 -1.0</_>
        <_>
          12 3 1 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 3 1 -1.0</_>
        <_>
          12 7 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 2 2 -1.0</_>
        <_>
          12 2 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 7 2 -1.0</_>
        <_>
          6 4 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 8 3 -1.0</_>
        <_>
          3 5 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 9 1 -1.0</_>
        <_>
          8 3 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 6 2 -1.0</_>
        <_>
          4 5 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 6 2 -1.0</_>
        <_>
          1 5 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 1 3 -1.0</_>
        <_>
          13 3 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 13 2 -1.0</_>
        <_>
          1 3 13 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 3 -1.0</_>
        <_>
          0 1 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 4 -1.0</_>
        <_>
          0 2 2 2 2.0</_>
        <_>
          2 4 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 12 2 -1.0</_>
        <_>
          6 3 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 2 -1.0</_>
        <_>
          5 1 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 3 5 -1.0</_>
        <_>
          1 1 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 1 8 -1.0</_>
        <_>
          13 4 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 6 -1.0</_>
        <_>
          0 5 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 3 -1.0</_>
        <_>
          0 2 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 1 -1.0</_>
        <_>
          5 0 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 2 5 -1.0</_>
        <_>
          6 0 1 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 2 2 -1.0</_>
        <_>
          13 3 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 6 4 -1.0</_>
        <_>
          7 2 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 1 2 -1.0</_>
        <_>
          4 7 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 3 2 -1.0</_>
        <_>
          3 3 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 2 3 -1.0</_>
        <_>
          1 3 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 14 3 -1.0</_>
        <_>
          0 4 14 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 6 -1.0</_>
        <_>
          0 4 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 2 3 -1.0</_>
        <_>
          6 3 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 6 -1.0</_>
        <_>
          1 3 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 11 2 -1.0</_>
        <_>
          3 2 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 3 5 -1.0</_>
        <_>
          1 3 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 12 2 -1.0</_>
        <_>
          4 3 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 10 4 -1.0</_>
        <_>
          2 0 5 2 2.0</_>
        <_>
          7 2 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 5 2 -1.0</_>
        <_>
          8 4 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 6 4 -1.0</_>
        <_>
          8 4 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 3 2 -1.0</_>
        <_>
          11 3 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 3 -1.0</_>
        <_>
          2 1 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 2 2 -1.0</_>
        <_>
          7 4 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 6 5 -1.0</_>
        <_>
          5 2 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 2 2 -1.0</_>
        <_>
          3 4 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 6 2 -1.0</_>
        <_>
          3 4 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 4 6 -1.0</_>
        <_>
          8 4 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 4 6 -1.0</_>
        <_>
          9 4 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 1 2 -1.0</_>
        <_>
          12 7 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 2 4 -1.0</_>
        <_>
          11 3 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 12 2 -1.0</_>
        <_>
          5 6 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 6 5 -1.0</_>
        <_>
          8 0 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 4 3 -1.0</_>
        <_>
          2 2 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 14 6 -1.0</_>
        <_>
          0 4 14 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 2 6 -1.0</_>
        <_>
          9 3 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 2 4 -1.0</_>
        <_>
          2 2 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 6 -1.0</_>
        <_>
          0 3 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 3 -1.0</_>
        <_>
          0 4 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 2 2 -1.0</_>
        <_>
          8 5 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 6 -1.0</_>
        <_>
          0 2 12 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 6 -1.0</_>
        <_>
          0 4 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 6 1 -1.0</_>
        <_>
          9 7 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 4 2 -1.0</_>
        <_>
          2 3 2 1 2.0</_>
        <_>
          4 4 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 10 2 -1.0</_>
        <_>
          9 3 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 9 5 -1.0</_>
        <_>
          5 1 3 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 2 6 -1.0</_>
        <_>
          13 1 1 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 9 3 -1.0</_>
        <_>
          8 3 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 3 5 -1.0</_>
        <_>
          10 1 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 4 2 -1.0</_>
        <_>
          10 1 2 1 2.0</_>
        <_>
          12 2 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 2 3 -1.0</_>
        <_>
          4 3 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 5 6 -1.0</_>
        <_>
          2 4 5 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 12 2 -1.0</_>
        <_>
          6 3 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 2 4 -1.0</_>
        <_>
          8 5 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 10 2 -1.0</_>
        <_>
          4 4 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 12 3 -1.0</_>
        <_>
          7 2 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 3 -1.0</_>
        <_>
          0 1 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 3 5 -1.0</_>
        <_>
          2 3 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 6 -1.0</_>
        <_>
          0 3 14 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 1 2 -1.0</_>
        <_>
          6 3 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 4 4 -1.0</_>
        <_>
          7 1 2 2 2.0</_>
        <_>
          9 3 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 2 4 -1.0</_>
        <_>
          10 0 1 2 2.0</_>
        <_>
          11 2 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 1 2 -1.0</_>
        <_>
          13 2 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 2 2 -1.0</_>
        <_>
          10 5 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 12 1 -1.0</_>
        <_>
          5 0 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 2 5 -1.0</_>
        <_>
          10 2 1 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 9 7 -1.0</_>
        <_>
          7 0 3 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 7 2 -1.0</_>
        <_>
          6 1 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 3 4 -1.0</_>
        <_>
          1 3 1 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 2 5 -1.0</_>
        <_>
          3 2 1 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 6 1 -1.0</_>
        <_>
          5 5 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 6 2 -1.0</_>
        <_>
          2 6 3 1 2.0</_>
        <_>
          5 7 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 9 6 -1.0</_>
        <_>
          2 4 9 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 10 2 -1.0</_>
        <_>
          0 3 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 12 1 -1.0</_>
        <_>
          4 3 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 4 -1.0</_>
        <_>
          0 2 1 2 2.0</_>
        <_>
          1 4 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 8 -1.0</_>
        <_>
          0 0 7 4 2.0</_>
        <_>
          7 4 7 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 6 6 -1.0</_>
        <_>
          7 2 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 1 4 -1.0</_>
        <_>
          8 6 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 3 4 -1.0</_>
        <_>
          10 2 1 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 4 2 -1.0</_>
        <_>
          12 4 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 3 -1.0</_>
        <_>
          0 3 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 9 2 -1.0</_>
        <_>
          4 6 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 2 1 -1.0</_>
        <_>
          6 3 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 6 1 -1.0</_>
        <_>
          3 4 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 10 2 -1.0</_>
        <_>
          2 2 5 1 2.0</_>
        <_>
          7 3 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 3 -1.0</_>
        <_>
          9 1 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 1 -1.0</_>
        <_>
          2 0 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 2 7 -1.0</_>
        <_>
          5 1 1 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 10 2 -1.0</_>
        <_>
          0 5 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 10 7 -1.0</_>
        <_>
          8 1 5 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 2 2 -1.0</_>
        <_>
          8 2 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 2 -1.0</_>
        <_>
          0 5 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 4 8 -1.0</_>
        <_>
          9 0 2 4 2.0</_>
        <_>
          11 4 2 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 3 5 -1.0</_>
        <_>
          9 3 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 3 2 -1.0</_>
        <_>
          6 6 1 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 3 5 -1.0</_>
        <_>
          2 1 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
