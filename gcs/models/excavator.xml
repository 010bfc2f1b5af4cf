<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>40</width>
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
  <stageNum>14</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.385618687e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -2.079236880e-02</internalNodes>
          <leafValues>
            5.841372013e-01 -5.107778907e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 2.794338949e-02</internalNodes>
          <leafValues>
            -3.819843531e-01 6.270681620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 2.262253501e-02</internalNodes>
          <leafValues>
            -2.931528986e-01 5.225034952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 8.807590231e-03</internalNodes>
          <leafValues>
            -2.648938298e-01 6.382040977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 1.022441778e-02</internalNodes>
          <leafValues>
            -1.855913252e-01 6.487057805e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -6.256617606e-03</internalNodes>
          <leafValues>
            4.102436304e-01 -2.956996262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -3.919046000e-02</internalNodes>
          <leafValues>
            4.405594766e-01 -2.315405756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 2.590429969e-03</internalNodes>
          <leafValues>
            -1.570421010e-01 5.825587511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -7.366835140e-03</internalNodes>
          <leafValues>
            4.413872659e-01 -2.446147650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.510890365e-03</internalNodes>
          <leafValues>
            5.075786710e-01 -2.132689804e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.451431990e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 10 1.193295140e-02</internalNodes>
          <leafValues>
            -4.005328715e-01 5.160183311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 1.103970036e-02</internalNodes>
          <leafValues>
            -5.161510110e-01 4.018529058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 7.598784752e-03</internalNodes>
          <leafValues>
            -2.320035547e-01 6.257032156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -1.252602600e-02</internalNodes>
          <leafValues>
            5.292111635e-01 -2.582473457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -4.818122834e-03</internalNodes>
          <leafValues>
            5.671173930e-01 -1.634102762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 8.269842714e-03</internalNodes>
          <leafValues>
            -2.413472533e-01 4.425568283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -1.780537963e-01</internalNodes>
          <leafValues>
            -6.752488017e-01 1.902932823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -4.234051798e-03</internalNodes>
          <leafValues>
            3.534390628e-01 -2.937690318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -2.691691276e-03</internalNodes>
          <leafValues>
            4.670651555e-01 -2.081513852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 1.768859103e-03</internalNodes>
          <leafValues>
            -1.656472981e-01 4.861942232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -7.940476760e-03</internalNodes>
          <leafValues>
            5.642951727e-01 -1.507845223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -1.016657334e-03</internalNodes>
          <leafValues>
            4.798882902e-01 -1.774134040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 1.605340745e-03</internalNodes>
          <leafValues>
            -1.928495020e-01 4.237673283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 2.618006431e-03</internalNodes>
          <leafValues>
            -2.112632990e-01 4.051828980e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.332191110e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 24 1.651604474e-02</internalNodes>
          <leafValues>
            -3.286071718e-01 4.918851554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -2.148272470e-02</internalNodes>
          <leafValues>
            3.429732323e-01 -4.390760362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -5.803653970e-03</internalNodes>
          <leafValues>
            4.985122383e-01 -2.131655663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 2.053305879e-02</internalNodes>
          <leafValues>
            -2.492423654e-01 4.357708991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 1.829642616e-02</internalNodes>
          <leafValues>
            -1.976417750e-01 5.006448627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -3.674227744e-03</internalNodes>
          <leafValues>
            2.113613933e-01 -4.036881030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 5.176694319e-02</internalNodes>
          <leafValues>
            1.321000308e-01 -7.529971600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 3.285783110e-03</internalNodes>
          <leafValues>
            -1.588647962e-01 5.439898372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -4.134284332e-03</internalNodes>
          <leafValues>
            3.272945285e-01 -2.500616908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -3.267804394e-03</internalNodes>
          <leafValues>
            3.709481955e-01 -1.760696173e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 1.371041778e-02</internalNodes>
          <leafValues>
            -1.454007775e-01 4.880254865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 4.762915429e-03</internalNodes>
          <leafValues>
            -2.923509479e-01 2.684162557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 3.750247881e-03</internalNodes>
          <leafValues>
            -1.465345919e-01 5.714716315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -1.165149733e-03</internalNodes>
          <leafValues>
            2.715451121e-01 -2.833647728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -3.150812350e-03</internalNodes>
          <leafValues>
            5.647747517e-01 -1.305267662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -4.062130582e-03</internalNodes>
          <leafValues>
            4.691930413e-01 -1.566097140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 6.446337327e-03</internalNodes>
          <leafValues>
            -1.388689131e-01 6.398160458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 2.370932838e-03</internalNodes>
          <leafValues>
            -1.583097279e-01 4.984668493e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.272543311e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 24 2.421557531e-02</internalNodes>
          <leafValues>
            -2.539208233e-01 5.143721700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 0 -3.088949248e-02</internalNodes>
          <leafValues>
            3.617858589e-01 -3.247005343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 1.388500445e-02</internalNodes>
          <leafValues>
            -3.144858181e-01 2.973179221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -6.330201402e-03</internalNodes>
          <leafValues>
            2.974925339e-01 -3.181036711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 8.447793312e-03</internalNodes>
          <leafValues>
            -1.753743142e-01 3.813147843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -1.000084542e-02</internalNodes>
          <leafValues>
            2.811128795e-01 -2.690836787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -4.635829944e-03</internalNodes>
          <leafValues>
            3.609934449e-01 -2.016243041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.935774810e-03</internalNodes>
          <leafValues>
            3.511640429e-01 -2.175178379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 1.401760057e-02</internalNodes>
          <leafValues>
            -3.146183789e-01 2.523000538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 8.408471476e-04</internalNodes>
          <leafValues>
            -1.556018889e-01 5.339342356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.089900173e-02</internalNodes>
          <leafValues>
            4.304145873e-01 -1.377945840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -1.004559826e-02</internalNodes>
          <leafValues>
            4.470788836e-01 -1.648799330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 7.068272680e-03</internalNodes>
          <leafValues>
            -2.131866068e-01 3.050682545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -1.634084061e-02</internalNodes>
          <leafValues>
            3.487522900e-01 -2.025088817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 3.480634186e-03</internalNodes>
          <leafValues>
            -1.722493470e-01 3.596726060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 7.147393189e-04</internalNodes>
          <leafValues>
            -1.349705905e-01 4.969830811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 9.636083618e-03</internalNodes>
          <leafValues>
            -1.124884710e-01 5.200155377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -1.307739876e-02</internalNodes>
          <leafValues>
            4.005299509e-01 -1.474509388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -4.771159962e-03</internalNodes>
          <leafValues>
            3.669487238e-01 -1.864308566e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -3.948125988e-03</internalNodes>
          <leafValues>
            3.767973483e-01 -1.659772396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 3.060401184e-03</internalNodes>
          <leafValues>
            -1.197595671e-01 4.460729957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 4.357154481e-03</internalNodes>
          <leafValues>
            -1.074567214e-01 5.417628884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -2.105930354e-03</internalNodes>
          <leafValues>
            2.241111100e-01 -2.535377741e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.204713464e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 10 9.814037010e-03</internalNodes>
          <leafValues>
            -3.996683359e-01 3.299863040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -3.120998293e-02</internalNodes>
          <leafValues>
            3.215797246e-01 -3.240371346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 1.568913343e-03</internalNodes>
          <leafValues>
            -3.131485879e-01 2.204681933e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -3.731928021e-02</internalNodes>
          <leafValues>
            3.088159263e-01 -2.206879705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 2.145162597e-02</internalNodes>
          <leafValues>
            -1.750942767e-01 3.890586197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 3.210910130e-03</internalNodes>
          <leafValues>
            -1.962444037e-01 4.151985049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -2.720533404e-03</internalNodes>
          <leafValues>
            4.610855579e-01 -1.293400675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 1.741387649e-03</internalNodes>
          <leafValues>
            -1.431624442e-01 4.359880090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 1.075708214e-02</internalNodes>
          <leafValues>
            -3.456892967e-01 2.183562368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -2.173973247e-03</internalNodes>
          <leafValues>
            3.030847013e-01 -2.184635550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 5.767276511e-03</internalNodes>
          <leafValues>
            -1.521692872e-01 4.422663748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -9.148999117e-03</internalNodes>
          <leafValues>
            2.995024025e-01 -2.079217434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 2.546368539e-02</internalNodes>
          <leafValues>
            -8.121550083e-02 6.049755812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -2.871552017e-03</internalNodes>
          <leafValues>
            3.875124454e-01 -1.546712369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 9.112660773e-03</internalNodes>
          <leafValues>
            -1.767462641e-01 4.595240653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -1.078929454e-01</internalNodes>
          <leafValues>
            -8.303643465e-01 1.069766358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 3.379085101e-03</internalNodes>
          <leafValues>
            -1.840363890e-01 3.578594923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -3.684028517e-03</internalNodes>
          <leafValues>
            2.826000154e-01 -1.833004504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -5.388722289e-03</internalNodes>
          <leafValues>
            3.631720245e-01 -1.894990355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -4.184060730e-03</internalNodes>
          <leafValues>
            2.977716327e-01 -1.829002649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 2.311142161e-03</internalNodes>
          <leafValues>
            -1.873430908e-01 3.880791366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 1.795835420e-02</internalNodes>
          <leafValues>
            -1.413815469e-01 3.764268160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -2.595650265e-03</internalNodes>
          <leafValues>
            5.212910175e-01 -9.852395952e-02</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.140121818e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 82 -2.811072581e-02</internalNodes>
          <leafValues>
            5.354330540e-01 -1.823056340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 2.674919926e-02</internalNodes>
          <leafValues>
            -3.970919251e-01 2.288930714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 3.862426383e-03</internalNodes>
          <leafValues>
            -3.196445107e-01 2.429313064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -1.693509705e-02</internalNodes>
          <leafValues>
            4.436374903e-01 -1.408807039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 1.532337442e-02</internalNodes>
          <leafValues>
            -1.209190637e-01 5.052471161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -2.653506026e-02</internalNodes>
          <leafValues>
            2.512424290e-01 -2.866870165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -5.886214320e-03</internalNodes>
          <leafValues>
            2.585526705e-01 -1.977149099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 3.369777463e-03</internalNodes>
          <leafValues>
            -1.219286099e-01 4.390433133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -9.787131567e-04</internalNodes>
          <leafValues>
            3.766481578e-01 -1.236738935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.836031377e-01</internalNodes>
          <leafValues>
            -8.084266782e-01 5.516347289e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 7.144425064e-03</internalNodes>
          <leafValues>
            -2.746558785e-01 2.093285322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -3.894519433e-02</internalNodes>
          <leafValues>
            4.169107974e-01 -1.394991726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 1.699724421e-02</internalNodes>
          <leafValues>
            -1.578485519e-01 3.791920245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 4.955553450e-03</internalNodes>
          <leafValues>
            -2.310010791e-01 2.324530929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -2.561288886e-03</internalNodes>
          <leafValues>
            5.340023041e-01 -7.901905477e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -5.222405773e-03</internalNodes>
          <leafValues>
            3.366112411e-01 -1.530708969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -4.661496263e-03</internalNodes>
          <leafValues>
            2.889832258e-01 -2.023487687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 3.394576255e-03</internalNodes>
          <leafValues>
            -1.214212179e-01 4.390434027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 2.350096358e-03</internalNodes>
          <leafValues>
            -1.320327669e-01 3.593480885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -2.635882050e-02</internalNodes>
          <leafValues>
            3.898736537e-01 -1.448392421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -5.197027326e-02</internalNodes>
          <leafValues>
            3.327609301e-01 -1.582135111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -1.661239308e-03</internalNodes>
          <leafValues>
            3.004496396e-01 -1.860964149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -3.199473023e-03</internalNodes>
          <leafValues>
            3.804442585e-01 -1.328811496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -2.134120837e-02</internalNodes>
          <leafValues>
            2.737488449e-01 -2.062111050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.318405475e-02</internalNodes>
          <leafValues>
            4.087161422e-01 -1.428753436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 3.416368738e-03</internalNodes>
          <leafValues>
            -7.898441702e-02 6.376565099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 6.497379392e-03</internalNodes>
          <leafValues>
            -1.041654125e-01 4.133005142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 1.021994976e-03</internalNodes>
          <leafValues>
            -2.109184712e-01 2.147565484e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.160525799e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 108 -2.780476352e-03</internalNodes>
          <leafValues>
            3.567447066e-01 -2.901178598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -2.169334702e-02</internalNodes>
          <leafValues>
            2.366404980e-01 -3.957801461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 5.378738046e-03</internalNodes>
          <leafValues>
            -3.348089457e-01 1.956979483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -5.711335223e-03</internalNodes>
          <leafValues>
            2.345233113e-01 -2.219533175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 2.607440576e-02</internalNodes>
          <leafValues>
            -2.768941820e-01 1.843698174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -1.144715352e-03</internalNodes>
          <leafValues>
            2.016991079e-01 -2.535804212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 3.405902768e-03</internalNodes>
          <leafValues>
            -1.113864407e-01 3.977464736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -1.336227404e-03</internalNodes>
          <leafValues>
            2.712654173e-01 -2.070991397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -1.752310432e-03</internalNodes>
          <leafValues>
            6.345278621e-01 -7.720325142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 4.011195619e-03</internalNodes>
          <leafValues>
            -1.037976518e-01 4.296660423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 1.518584639e-01</internalNodes>
          <leafValues>
            5.693713948e-02 -7.184941769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 1.324245334e-01</internalNodes>
          <leafValues>
            -1.053452417e-01 5.428280234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -1.913310215e-02</internalNodes>
          <leafValues>
            3.206633925e-01 -1.867808402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.813757792e-02</internalNodes>
          <leafValues>
            4.142495096e-01 -1.079490930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 7.275582291e-03</internalNodes>
          <leafValues>
            -1.106603369e-01 4.735111296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 1.172095444e-02</internalNodes>
          <leafValues>
            -2.237811387e-01 2.555598617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -1.337129772e-01</internalNodes>
          <leafValues>
            -9.122013450e-01 5.408733338e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -2.613530960e-03</internalNodes>
          <leafValues>
            2.923685610e-01 -1.850623488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 1.448873663e-03</internalNodes>
          <leafValues>
            -1.588625908e-01 3.367156982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -4.473628011e-03</internalNodes>
          <leafValues>
            3.642929196e-01 -1.206136644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -4.028160125e-03</internalNodes>
          <leafValues>
            3.123878539e-01 -1.501967758e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 5.725132069e-04</internalNodes>
          <leafValues>
            -1.319612563e-01 3.789893091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -4.444768652e-03</internalNodes>
          <leafValues>
            5.281574726e-01 -7.161600888e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 1.363178901e-02</internalNodes>
          <leafValues>
            -3.092212677e-01 1.504009664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 6.693939678e-03</internalNodes>
          <leafValues>
            -1.154750958e-01 4.138836265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 1.783717074e-03</internalNodes>
          <leafValues>
            -1.855925322e-01 2.567432523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -8.864180744e-02</internalNodes>
          <leafValues>
            -7.519140840e-01 6.896402687e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 2.702506259e-02</internalNodes>
          <leafValues>
            3.821729869e-02 -8.136999011e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.115888834e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 24 1.103934553e-02</internalNodes>
          <leafValues>
            -3.528138399e-01 3.029739857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -2.172530070e-02</internalNodes>
          <leafValues>
            2.578309774e-01 -2.824508846e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -1.032860763e-02</internalNodes>
          <leafValues>
            3.020101190e-01 -1.904884577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 7.870962843e-03</internalNodes>
          <leafValues>
            -2.160023898e-01 2.585347891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -1.231015753e-02</internalNodes>
          <leafValues>
            -7.978249788e-01 4.037433118e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 2.552643884e-03</internalNodes>
          <leafValues>
            -2.855600715e-01 1.557700336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 8.423709311e-03</internalNodes>
          <leafValues>
            -1.229733229e-01 3.752727509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -8.288242668e-02</internalNodes>
          <leafValues>
            2.305855155e-01 -2.351447195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 1.986479461e-01</internalNodes>
          <leafValues>
            1.022336632e-01 -7.167056203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 6.287151482e-03</internalNodes>
          <leafValues>
            -1.593755782e-01 2.996367812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -5.079229362e-03</internalNodes>
          <leafValues>
            3.245947063e-01 -1.554922462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -2.390390728e-03</internalNodes>
          <leafValues>
            3.166651726e-01 -1.817836463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -1.042489242e-02</internalNodes>
          <leafValues>
            3.097043931e-01 -1.908458620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 2.366150543e-02</internalNodes>
          <leafValues>
            -1.308597326e-01 5.159522295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -3.050394729e-02</internalNodes>
          <leafValues>
            4.211676717e-01 -8.542105556e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -7.033461705e-03</internalNodes>
          <leafValues>
            4.016991556e-01 -1.189415380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 2.683404135e-03</internalNodes>
          <leafValues>
            -1.974008381e-01 2.545701265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 1.775318291e-03</internalNodes>
          <leafValues>
            -1.003659517e-01 4.204026759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -3.759845626e-03</internalNodes>
          <leafValues>
            -6.369264126e-01 7.799436152e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -1.990512758e-02</internalNodes>
          <leafValues>
            -7.330953479e-01 4.393706843e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -1.952531165e-03</internalNodes>
          <leafValues>
            3.224583566e-01 -1.235837415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -1.005315967e-02</internalNodes>
          <leafValues>
            2.981261611e-01 -1.289441437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 1.540689729e-02</internalNodes>
          <leafValues>
            -1.404199004e-01 3.172929585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 1.227967441e-03</internalNodes>
          <leafValues>
            -1.384374648e-01 2.771652937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 2.929268777e-02</internalNodes>
          <leafValues>
            -7.752712071e-02 4.783181846e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 3.586568683e-02</internalNodes>
          <leafValues>
            -2.645978630e-01 1.773025841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 3.907117061e-03</internalNodes>
          <leafValues>
            -1.890523881e-01 2.118321061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -2.594524529e-03</internalNodes>
          <leafValues>
            -5.388786197e-01 8.001279831e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 1.263150480e-03</internalNodes>
          <leafValues>
            5.867305771e-02 -6.240126491e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 7.508210838e-03</internalNodes>
          <leafValues>
            -1.311967969e-01 3.316450417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 1.184663624e-01</internalNodes>
          <leafValues>
            8.023923635e-02 -5.271783471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -1.730975509e-01</internalNodes>
          <leafValues>
            -8.733265996e-01 4.373154044e-02</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>33</maxWeakCount>
      <stageThreshold>-1.148788691e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 162 1.204878744e-02</internalNodes>
          <leafValues>
            -2.619961500e-01 2.849686742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -1.241194922e-02</internalNodes>
          <leafValues>
            2.184891850e-01 -3.058248162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 8.984049782e-03</internalNodes>
          <leafValues>
            -3.031513393e-01 2.118185163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -4.415260628e-03</internalNodes>
          <leafValues>
            5.499498844e-01 -7.374253869e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -1.576396986e-03</internalNodes>
          <leafValues>
            2.369782329e-01 -2.421056628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -1.942878589e-02</internalNodes>
          <leafValues>
            3.672786057e-01 -1.844339669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -9.805455804e-03</internalNodes>
          <leafValues>
            4.419837296e-01 -1.306117326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 1.547518279e-02</internalNodes>
          <leafValues>
            -1.066422686e-01 5.971570611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -4.754008725e-03</internalNodes>
          <leafValues>
            3.727378547e-01 -1.062158197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -1.384806912e-02</internalNodes>
          <leafValues>
            4.703267515e-01 -9.652885050e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 3.131551202e-03</internalNodes>
          <leafValues>
            -1.408105344e-01 3.870121837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -3.511362709e-03</internalNodes>
          <leafValues>
            3.766872287e-01 -1.205705553e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 8.622168563e-03</internalNodes>
          <leafValues>
            -3.384146094e-01 1.261877716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -2.661489323e-02</internalNodes>
          <leafValues>
            -6.500408649e-01 8.566700667e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -4.316980019e-03</internalNodes>
          <leafValues>
            4.243845642e-01 -1.306144893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -4.699722864e-03</internalNodes>
          <leafValues>
            5.056924224e-01 -7.157399505e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -3.757050727e-03</internalNodes>
          <leafValues>
            3.461369872e-01 -1.394676119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -6.633886136e-03</internalNodes>
          <leafValues>
            3.767037094e-01 -1.344641894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -2.591362968e-02</internalNodes>
          <leafValues>
            -5.604399443e-01 7.844121009e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 3.703502566e-02</internalNodes>
          <leafValues>
            4.216496646e-02 -7.415344119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -7.967477664e-03</internalNodes>
          <leafValues>
            -5.775558352e-01 5.967969820e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -3.980718553e-03</internalNodes>
          <leafValues>
            3.090186119e-01 -1.387170404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 7.114197128e-03</internalNodes>
          <leafValues>
            -7.675989717e-02 4.943792522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -4.856209853e-04</internalNodes>
          <leafValues>
            1.764305085e-01 -2.864005268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 7.027818821e-03</internalNodes>
          <leafValues>
            -9.126216173e-02 4.046275914e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -4.696015734e-03</internalNodes>
          <leafValues>
            2.540249228e-01 -1.608231515e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 8.498052135e-03</internalNodes>
          <leafValues>
            -1.092136204e-01 3.810502887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -8.283582330e-02</internalNodes>
          <leafValues>
            -7.737476826e-01 5.199463665e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -2.014541533e-03</internalNodes>
          <leafValues>
            2.226866782e-01 -1.885206401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -6.684357300e-03</internalNodes>
          <leafValues>
            6.993036270e-01 -6.430843472e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -7.737333886e-03</internalNodes>
          <leafValues>
            2.603906691e-01 -1.540770531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -1.530202292e-02</internalNodes>
          <leafValues>
            4.340761900e-01 -8.750273287e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -2.467866871e-04</internalNodes>
          <leafValues>
            2.155133933e-01 -1.858598739e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>39</maxWeakCount>
      <stageThreshold>-1.201021791e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 193 -6.748959422e-02</internalNodes>
          <leafValues>
            2.861476243e-01 -2.799208760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 9.244769812e-02</internalNodes>
          <leafValues>
            -1.235495582e-01 4.925845563e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -3.779825289e-03</internalNodes>
          <leafValues>
            2.423292249e-01 -2.176471949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -5.601173267e-03</internalNodes>
          <leafValues>
            3.563850522e-01 -1.627211273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 3.737562336e-03</internalNodes>
          <leafValues>
            -2.762187421e-01 1.712749898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 1.478696824e-03</internalNodes>
          <leafValues>
            -1.013863161e-01 3.547113836e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -2.525128890e-03</internalNodes>
          <leafValues>
            3.299879730e-01 -1.433941126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 6.903941976e-04</internalNodes>
          <leafValues>
            -2.727653086e-01 1.771495342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 6.231860071e-02</internalNodes>
          <leafValues>
            7.389343530e-02 -7.802853584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 1.352722291e-03</internalNodes>
          <leafValues>
            -1.774479002e-01 2.433745116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -1.436429471e-02</internalNodes>
          <leafValues>
            -6.321882606e-01 7.204558700e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 8.871977031e-02</internalNodes>
          <leafValues>
            3.496632352e-02 -7.001704574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -1.958973333e-02</internalNodes>
          <leafValues>
            2.942218781e-01 -1.396439672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -7.120009046e-03</internalNodes>
          <leafValues>
            2.621947229e-01 -1.570939869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -6.511232350e-04</internalNodes>
          <leafValues>
            2.472412735e-01 -1.693086028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 8.243599907e-03</internalNodes>
          <leafValues>
            6.268198043e-02 -6.597502828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 5.682282522e-02</internalNodes>
          <leafValues>
            -1.594516933e-01 2.730554640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -1.584008150e-02</internalNodes>
          <leafValues>
            3.554256558e-01 -1.342260242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 1.312374230e-02</internalNodes>
          <leafValues>
            -1.019439399e-01 4.052624404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 2.571194470e-01</internalNodes>
          <leafValues>
            -6.446137279e-02 5.824632645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -1.116054133e-03</internalNodes>
          <leafValues>
            -4.455288351e-01 8.008037508e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -8.601924405e-03</internalNodes>
          <leafValues>
            3.716545105e-01 -1.212180853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 1.105955336e-02</internalNodes>
          <leafValues>
            -2.042329460e-01 1.941233277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 2.778603230e-03</internalNodes>
          <leafValues>
            -1.262292415e-01 3.038510084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -3.704397380e-02</internalNodes>
          <leafValues>
            3.382824659e-01 -1.248778924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 3.319845349e-02</internalNodes>
          <leafValues>
            -1.226461232e-01 3.338001966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 2.959458157e-03</internalNodes>
          <leafValues>
            -1.113151088e-01 3.567746878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -2.029780764e-03</internalNodes>
          <leafValues>
            -3.676608205e-01 1.115105599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 7.500966894e-04</internalNodes>
          <leafValues>
            -1.077924073e-01 3.937987387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 4.991536960e-03</internalNodes>
          <leafValues>
            -8.037714660e-02 4.222157300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -3.216182347e-03</internalNodes>
          <leafValues>
            1.815981269e-01 -2.053041458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -4.747753032e-03</internalNodes>
          <leafValues>
            3.014965355e-01 -1.218886077e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 3.575283336e-03</internalNodes>
          <leafValues>
            -1.067403257e-01 3.802804649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -8.367967093e-04</internalNodes>
          <leafValues>
            -5.705533028e-01 7.770198584e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 4.568129778e-03</internalNodes>
          <leafValues>
            -2.676681280e-01 1.227122322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -2.940210514e-03</internalNodes>
          <leafValues>
            3.562466800e-01 -1.081452966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -3.792510182e-02</internalNodes>
          <leafValues>
            1.908431947e-01 -1.887891144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.664671600e-01</internalNodes>
          <leafValues>
            -6.698763967e-01 5.404640734e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -2.800705843e-02</internalNodes>
          <leafValues>
            2.608509660e-01 -1.419874728e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>42</maxWeakCount>
      <stageThreshold>-1.076602221e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 226 2.422499657e-02</internalNodes>
          <leafValues>
            -1.657587588e-01 4.398758709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 0 -4.270168394e-02</internalNodes>
          <leafValues>
            2.609638572e-01 -2.543011308e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -1.191686653e-02</internalNodes>
          <leafValues>
            2.572320104e-01 -1.656847894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -1.000561751e-02</internalNodes>
          <leafValues>
            2.148905694e-01 -2.249485254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 5.675298627e-03</internalNodes>
          <leafValues>
            -4.693897441e-02 5.673962831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 2.093058825e-02</internalNodes>
          <leafValues>
            -1.903245151e-01 2.140262276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 6.394673605e-03</internalNodes>
          <leafValues>
            -2.106728107e-01 2.269835770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -3.063217970e-03</internalNodes>
          <leafValues>
            1.934017092e-01 -2.274719179e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -3.814309835e-03</internalNodes>
          <leafValues>
            3.482914865e-01 -1.073473543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 2.977936715e-02</internalNodes>
          <leafValues>
            -2.070394903e-01 2.497638017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 -8.068221505e-04</internalNodes>
          <leafValues>
            1.860579550e-01 -2.234120071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -1.997431275e-03</internalNodes>
          <leafValues>
            3.357469738e-01 -1.453121305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 7.008837909e-02</internalNodes>
          <leafValues>
            7.268583775e-02 -6.971217394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -2.291595563e-02</internalNodes>
          <leafValues>
            4.450762868e-01 -9.691459686e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -7.274006493e-04</internalNodes>
          <leafValues>
            2.247287184e-01 -1.826256067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 2.731865272e-03</internalNodes>
          <leafValues>
            6.179498881e-02 -5.778115392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 3.306803294e-03</internalNodes>
          <leafValues>
            -1.194085255e-01 3.412117362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -7.655178197e-03</internalNodes>
          <leafValues>
            1.960410625e-01 -1.905887425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 1.372381859e-02</internalNodes>
          <leafValues>
            -1.007049307e-01 3.634617925e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -6.019343156e-03</internalNodes>
          <leafValues>
            -6.103368402e-01 6.324518472e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -2.242391929e-02</internalNodes>
          <leafValues>
            -5.818691254e-01 4.430921376e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 5.053084344e-03</internalNodes>
          <leafValues>
            -6.187363714e-02 5.533416271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -4.430109635e-03</internalNodes>
          <leafValues>
            4.209162295e-01 -7.272807509e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -7.469041273e-03</internalNodes>
          <leafValues>
            2.589221001e-01 -1.375444382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 8.440153301e-02</internalNodes>
          <leafValues>
            5.891660228e-02 -5.844783187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 6.796390284e-03</internalNodes>
          <leafValues>
            -1.198796406e-01 3.089302778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 3.880216274e-03</internalNodes>
          <leafValues>
            6.969200820e-02 -5.029744506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 6.531841354e-04</internalNodes>
          <leafValues>
            -2.085189819e-01 1.603376418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 1.109542046e-02</internalNodes>
          <leafValues>
            4.221905395e-02 -8.333191276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 -2.884844318e-02</internalNodes>
          <leafValues>
            4.858650863e-01 -8.087015897e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -6.578107364e-03</internalNodes>
          <leafValues>
            -4.629272521e-01 7.803225517e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -3.443311900e-02</internalNodes>
          <leafValues>
            -7.681425214e-01 3.828641027e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 1.477189548e-02</internalNodes>
          <leafValues>
            -1.207301542e-01 2.801538706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -2.256359160e-02</internalNodes>
          <leafValues>
            -7.009418011e-01 4.854393005e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -2.570274286e-03</internalNodes>
          <leafValues>
            3.622829020e-01 -9.957831353e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -5.067537073e-03</internalNodes>
          <leafValues>
            2.705368698e-01 -1.518741101e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -1.363828313e-03</internalNodes>
          <leafValues>
            2.648942769e-01 -1.348523200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -6.530134007e-03</internalNodes>
          <leafValues>
            2.795671821e-01 -1.260356605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 8.455215953e-03</internalNodes>
          <leafValues>
            -1.438309848e-01 2.314885408e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 1.530311722e-02</internalNodes>
          <leafValues>
            -7.444204390e-02 4.046919048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 1.437921375e-01</internalNodes>
          <leafValues>
            -1.103414595e-01 3.130517602e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -9.540212899e-02</internalNodes>
          <leafValues>
            3.701908290e-01 -1.030136049e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-8.101934791e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 10 1.171467919e-02</internalNodes>
          <leafValues>
            5.917159840e-02 5.555555820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 1.891818047e-01</internalNodes>
          <leafValues>
            -9.810213745e-02 4.745550454e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -1.600918709e-03</internalNodes>
          <leafValues>
            -5.054590702e-01 1.131487042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 3.303271718e-03</internalNodes>
          <leafValues>
            -1.441498697e-01 3.013469577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 7.717232220e-03</internalNodes>
          <leafValues>
            -2.255711704e-01 2.012502849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -3.196613863e-03</internalNodes>
          <leafValues>
            1.920677274e-01 -2.040524930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 2.902589738e-02</internalNodes>
          <leafValues>
            -8.013000339e-02 5.439815521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -1.433166023e-02</internalNodes>
          <leafValues>
            1.387492269e-01 -3.371279538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 2.363712061e-03</internalNodes>
          <leafValues>
            -2.124662399e-01 2.031765282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 6.104907952e-03</internalNodes>
          <leafValues>
            -9.613505006e-02 4.986139536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -2.126777768e-01</internalNodes>
          <leafValues>
            -6.579960585e-01 6.457591057e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -4.973761272e-03</internalNodes>
          <leafValues>
            -6.518474817e-01 5.403495580e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 -5.609099288e-03</internalNodes>
          <leafValues>
            4.644180238e-01 -8.889036626e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -2.826175187e-03</internalNodes>
          <leafValues>
            3.064667284e-01 -1.861242950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 1.814033836e-03</internalNodes>
          <leafValues>
            -2.087040842e-01 2.027556896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -6.683117151e-02</internalNodes>
          <leafValues>
            -7.652258873e-01 5.382754654e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -4.525618628e-03</internalNodes>
          <leafValues>
            4.763711989e-01 -9.981600195e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -6.075468846e-03</internalNodes>
          <leafValues>
            -8.031444550e-01 5.644422770e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -4.792149365e-02</internalNodes>
          <leafValues>
            4.983632863e-01 -7.984001189e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -4.638841376e-03</internalNodes>
          <leafValues>
            -7.731272578e-01 5.083733425e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -4.858397879e-03</internalNodes>
          <leafValues>
            3.706403673e-01 -1.027442589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 4.898332059e-03</internalNodes>
          <leafValues>
            -1.205216199e-01 2.910278440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 4.792661872e-03</internalNodes>
          <leafValues>
            -7.872882485e-02 4.133036137e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 2.034251019e-02</internalNodes>
          <leafValues>
            -8.292686939e-02 4.822041988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -4.547880031e-03</internalNodes>
          <leafValues>
            2.827804387e-01 -1.409184784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 3.474361729e-03</internalNodes>
          <leafValues>
            -9.700707346e-02 3.780365586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -1.210671738e-01</internalNodes>
          <leafValues>
            3.081214726e-01 -1.125132963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -3.418495134e-02</internalNodes>
          <leafValues>
            2.891461551e-01 -1.412508339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -7.755283266e-02</internalNodes>
          <leafValues>
            -6.640451550e-01 6.058676541e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 3.914394416e-03</internalNodes>
          <leafValues>
            -1.371054947e-01 3.007848859e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 1.170576885e-01</internalNodes>
          <leafValues>
            7.240492851e-02 -5.222023129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -4.859868437e-03</internalNodes>
          <leafValues>
            2.934372425e-01 -1.374717057e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 3.841535654e-03</internalNodes>
          <leafValues>
            -2.189404368e-01 1.895468533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -3.440478817e-03</internalNodes>
          <leafValues>
            2.751036286e-01 -1.484249681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 1.580967009e-02</internalNodes>
          <leafValues>
            8.084537089e-02 -4.875290096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 2.273714170e-03</internalNodes>
          <leafValues>
            -1.363580078e-01 2.781805992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 -5.026089493e-03</internalNodes>
          <leafValues>
            2.235696912e-01 -1.635688692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 5.091235507e-04</internalNodes>
          <leafValues>
            -1.906777024e-01 2.058621198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -3.173027039e-01</internalNodes>
          <leafValues>
            -8.661496639e-01 4.581353068e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 9.117566049e-03</internalNodes>
          <leafValues>
            -1.422525644e-01 2.844986618e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 -1.926993951e-02</internalNodes>
          <leafValues>
            -6.607270837e-01 5.847091228e-02</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-3.888229430e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 1 2.680265158e-02</internalNodes>
          <leafValues>
            3.750000000e-01 7.530576587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 -2.865641937e-02</internalNodes>
          <leafValues>
            4.938616753e-01 -4.280165955e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 3.552704118e-03</internalNodes>
          <leafValues>
            -2.417371124e-01 2.362490445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -1.176690217e-02</internalNodes>
          <leafValues>
            2.080749869e-01 -2.666814923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 -6.715095369e-04</internalNodes>
          <leafValues>
            3.936095536e-01 -1.256295294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 7.858546451e-03</internalNodes>
          <leafValues>
            -9.494139254e-02 5.939299464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -1.624877006e-02</internalNodes>
          <leafValues>
            -5.476997495e-01 7.800569385e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -6.860772613e-03</internalNodes>
          <leafValues>
            -4.218361974e-01 1.042497456e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 4.319335800e-03</internalNodes>
          <leafValues>
            -1.238243878e-01 3.764703274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 3.870259388e-04</internalNodes>
          <leafValues>
            -1.546822041e-01 3.134354353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 -7.118957117e-03</internalNodes>
          <leafValues>
            2.385819256e-01 -2.098736316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -1.679380983e-01</internalNodes>
          <leafValues>
            -8.989948034e-01 6.075217575e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -5.643556360e-03</internalNodes>
          <leafValues>
            3.706497848e-01 -1.433124691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 1.369850244e-02</internalNodes>
          <leafValues>
            -1.562153697e-01 3.013311028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -1.430998789e-03</internalNodes>
          <leafValues>
            -3.723523021e-01 1.352498680e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 -7.389880717e-03</internalNodes>
          <leafValues>
            3.418666124e-01 -1.488471776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -1.816886365e-01</internalNodes>
          <leafValues>
            3.145755827e-01 -1.487336904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 2.418425400e-03</internalNodes>
          <leafValues>
            -2.140020877e-01 2.461487651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -1.382233808e-03</internalNodes>
          <leafValues>
            3.764155805e-01 -1.403749436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -9.970264509e-04</internalNodes>
          <leafValues>
            2.208403051e-01 -1.941405237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -2.958873659e-02</internalNodes>
          <leafValues>
            -7.945882082e-01 5.654847622e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -1.678158878e-03</internalNodes>
          <leafValues>
            -4.657570124e-01 8.497785032e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 2.728218678e-03</internalNodes>
          <leafValues>
            1.076526940e-01 -3.887753189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 2.021057531e-02</internalNodes>
          <leafValues>
            -1.093865857e-01 4.273348749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 1.160380710e-02</internalNodes>
          <leafValues>
            -1.114435866e-01 4.827516377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 4.176709801e-03</internalNodes>
          <leafValues>
            -2.599157989e-01 1.779783070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -6.798955146e-04</internalNodes>
          <leafValues>
            2.593241334e-01 -1.807692647e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 3.682617797e-03</internalNodes>
          <leafValues>
            1.087412983e-01 -3.997574747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 1.512872055e-03</internalNodes>
          <leafValues>
            -1.786742508e-01 2.236729711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -1.007554214e-02</internalNodes>
          <leafValues>
            3.164138198e-01 -1.456234306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 1.120267063e-01</internalNodes>
          <leafValues>
            7.765912265e-02 -5.592075586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 1.999335736e-02</internalNodes>
          <leafValues>
            -1.085961312e-01 4.233487248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -1.308893412e-02</internalNodes>
          <leafValues>
            4.533784389e-01 -9.215950221e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 3.812413663e-03</internalNodes>
          <leafValues>
            -2.130974680e-01 2.133954018e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -9.916054551e-04</internalNodes>
          <leafValues>
            -3.300796151e-01 1.385784149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 2.667462081e-02</internalNodes>
          <leafValues>
            -7.748659700e-02 6.039793491e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 3.375967732e-03</internalNodes>
          <leafValues>
            1.232443005e-01 -3.806578219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 3.086709417e-02</internalNodes>
          <leafValues>
            5.864043161e-02 -7.032474875e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>30</maxWeakCount>
      <stageThreshold>3.261670843e-02</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 333 4.605478048e-02</internalNodes>
          <leafValues>
            8.248175383e-01 -1.000000000e+00</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 -3.868428618e-02</internalNodes>
          <leafValues>
            7.350834012e-01 1.710350066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 2.665428519e-01</internalNodes>
          <leafValues>
            -5.787623301e-02 7.699147463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -1.787019544e-03</internalNodes>
          <leafValues>
            5.412271619e-01 -1.291474551e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 2.692881972e-03</internalNodes>
          <leafValues>
            1.452426761e-01 -4.104121327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -7.633945905e-03</internalNodes>
          <leafValues>
            6.177077889e-01 -1.130214557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -1.193967368e-02</internalNodes>
          <leafValues>
            3.831862807e-01 -1.713140309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 3.242485458e-03</internalNodes>
          <leafValues>
            -1.418470442e-01 4.492857754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 1.124188537e-03</internalNodes>
          <leafValues>
            -1.845717579e-01 3.497261405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 2.612129902e-04</internalNodes>
          <leafValues>
            -1.709393263e-01 3.789964318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -4.021969624e-03</internalNodes>
          <leafValues>
            4.313557446e-01 -1.582023203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 1.688910648e-03</internalNodes>
          <leafValues>
            -7.236171514e-02 7.821802497e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 2.487596124e-03</internalNodes>
          <leafValues>
            -2.668403983e-01 2.358959168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 1.273564645e-03</internalNodes>
          <leafValues>
            -1.472487152e-01 4.430723488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -1.954650972e-03</internalNodes>
          <leafValues>
            3.476700485e-01 -2.104632407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 -3.035788424e-03</internalNodes>
          <leafValues>
            3.801885247e-01 -1.641171128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -7.181582972e-03</internalNodes>
          <leafValues>
            5.621041059e-01 -1.232499108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -3.061933443e-03</internalNodes>
          <leafValues>
            2.970968783e-01 -2.036242634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 1.241369173e-03</internalNodes>
          <leafValues>
            -1.530982703e-01 4.127164483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -9.294771007e-04</internalNodes>
          <leafValues>
            3.127792776e-01 -2.408613712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 9.156959131e-03</internalNodes>
          <leafValues>
            -2.819809616e-01 2.183010578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 7.202038541e-03</internalNodes>
          <leafValues>
            -9.647990018e-02 5.958932042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -2.942338353e-03</internalNodes>
          <leafValues>
            3.083417714e-01 -1.881397516e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 2.464013873e-03</internalNodes>
          <leafValues>
            -1.120266169e-01 5.529960394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -3.661592025e-03</internalNodes>
          <leafValues>
            2.638883889e-01 -2.537941635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 2.185503487e-03</internalNodes>
          <leafValues>
            1.339220703e-01 -4.704588950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 2.500889823e-03</internalNodes>
          <leafValues>
            -9.431544691e-02 6.665676236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 1.613253495e-03</internalNodes>
          <leafValues>
            -1.502023339e-01 3.623223603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 4.787121434e-04</internalNodes>
          <leafValues>
            -1.804285198e-01 3.654825091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 2.018765360e-02</internalNodes>
          <leafValues>
            -3.332372308e-01 1.964457482e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          12 5 12 8 -1.0</_>
        <_>
          16 5 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 14 8 -1.0</_>
        <_>
          4 3 7 4 2.0</_>
        <_>
          11 7 7 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 12 5 -1.0</_>
        <_>
          18 1 6 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 10 4 -1.0</_>
        <_>
          12 9 5 2 2.0</_>
        <_>
          17 11 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 8 6 -1.0</_>
        <_>
          8 7 4 3 2.0</_>
        <_>
          12 10 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 5 8 7 -1.0</_>
        <_>
          32 5 4 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 26 8 -1.0</_>
        <_>
          10 2 13 4 2.0</_>
        <_>
          23 6 13 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 2 16 -1.0</_>
        <_>
          15 0 1 8 2.0</_>
        <_>
          16 8 1 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 10 4 -1.0</_>
        <_>
          4 11 5 2 2.0</_>
        <_>
          9 13 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 6 3 -1.0</_>
        <_>
          18 8 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 6 10 -1.0</_>
        <_>
          8 2 3 5 2.0</_>
        <_>
          11 7 3 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 8 13 -1.0</_>
        <_>
          21 0 4 13 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 8 4 -1.0</_>
        <_>
          13 10 4 2 2.0</_>
        <_>
          17 12 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 12 4 -1.0</_>
        <_>
          8 2 6 2 2.0</_>
        <_>
          14 4 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 18 2 -1.0</_>
        <_>
          8 6 9 1 2.0</_>
        <_>
          17 7 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 7 12 6 -1.0</_>
        <_>
          23 7 6 3 2.0</_>
        <_>
          29 10 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 39 7 -1.0</_>
        <_>
          14 6 13 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 18 2 -1.0</_>
        <_>
          3 2 18 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 15 3 -1.0</_>
        <_>
          5 1 15 1 3.0</_></rects>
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
          13 8 24 2 -1.0</_>
        <_>
          13 8 12 1 2.0</_>
        <_>
          25 9 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 8 2 3 -1.0</_>
        <_>
          20 9 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 6 1 -1.0</_>
        <_>
          13 4 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 19 2 -1.0</_>
        <_>
          7 8 19 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 10 6 -1.0</_>
        <_>
          7 4 5 3 2.0</_>
        <_>
          12 7 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 15 7 -1.0</_>
        <_>
          15 5 5 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 6 4 -1.0</_>
        <_>
          3 4 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 14 3 -1.0</_>
        <_>
          17 1 7 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 12 6 -1.0</_>
        <_>
          12 9 6 3 2.0</_>
        <_>
          18 12 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 5 12 6 -1.0</_>
        <_>
          30 5 6 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 12 6 -1.0</_>
        <_>
          23 6 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 4 4 -1.0</_>
        <_>
          11 2 2 2 2.0</_>
        <_>
          13 4 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 6 6 -1.0</_>
        <_>
          6 8 2 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 6 4 8 -1.0</_>
        <_>
          34 6 2 4 2.0</_>
        <_>
          36 10 2 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 12 4 -1.0</_>
        <_>
          11 12 6 2 2.0</_>
        <_>
          17 14 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 9 6 -1.0</_>
        <_>
          8 7 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 2 10 -1.0</_>
        <_>
          15 4 1 5 2.0</_>
        <_>
          16 9 1 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 20 2 -1.0</_>
        <_>
          3 1 20 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 3 5 -1.0</_>
        <_>
          14 2 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 7 7 3 -1.0</_>
        <_>
          21 8 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 16 4 -1.0</_>
        <_>
          18 0 8 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 8 10 -1.0</_>
        <_>
          1 6 4 5 2.0</_>
        <_>
          5 11 4 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 7 4 6 -1.0</_>
        <_>
          32 10 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 8 8 -1.0</_>
        <_>
          5 8 4 4 2.0</_>
        <_>
          9 12 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 11 3 -1.0</_>
        <_>
          16 8 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 10 3 -1.0</_>
        <_>
          16 6 10 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 15 11 -1.0</_>
        <_>
          24 3 5 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 3 1 -1.0</_>
        <_>
          15 3 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 8 4 -1.0</_>
        <_>
          16 9 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 10 4 -1.0</_>
        <_>
          9 5 5 2 2.0</_>
        <_>
          14 7 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 5 6 -1.0</_>
        <_>
          14 7 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 9 7 -1.0</_>
        <_>
          14 4 3 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 13 2 -1.0</_>
        <_>
          5 15 13 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 3 1 -1.0</_>
        <_>
          16 5 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 4 10 -1.0</_>
        <_>
          13 3 2 5 2.0</_>
        <_>
          15 8 2 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 6 12 -1.0</_>
        <_>
          3 3 2 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 11 3 -1.0</_>
        <_>
          14 7 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 17 3 -1.0</_>
        <_>
          6 9 17 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 3 12 -1.0</_>
        <_>
          3 1 1 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 4 4 -1.0</_>
        <_>
          11 1 2 2 2.0</_>
        <_>
          13 3 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 14 4 -1.0</_>
        <_>
          13 2 14 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 12 8 -1.0</_>
        <_>
          15 3 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 5 6 6 -1.0</_>
        <_>
          37 5 3 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 32 8 -1.0</_>
        <_>
          8 2 16 4 2.0</_>
        <_>
          24 6 16 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 22 4 -1.0</_>
        <_>
          9 10 11 2 2.0</_>
        <_>
          20 12 11 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 16 2 -1.0</_>
        <_>
          6 1 8 1 2.0</_>
        <_>
          14 2 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 10 2 -1.0</_>
        <_>
          10 1 5 1 2.0</_>
        <_>
          15 2 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 2 4 -1.0</_>
        <_>
          15 1 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 12 15 -1.0</_>
        <_>
          22 1 6 15 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 9 3 -1.0</_>
        <_>
          19 8 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 9 3 -1.0</_>
        <_>
          3 6 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 14 4 -1.0</_>
        <_>
          11 12 7 2 2.0</_>
        <_>
          18 14 7 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 6 3 -1.0</_>
        <_>
          14 8 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 10 4 -1.0</_>
        <_>
          10 5 5 2 2.0</_>
        <_>
          15 7 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 13 12 -1.0</_>
        <_>
          2 6 13 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 4 6 -1.0</_>
        <_>
          16 7 2 3 2.0</_>
        <_>
          18 10 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 4 6 -1.0</_>
        <_>
          4 9 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 6 6 -1.0</_>
        <_>
          5 6 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 21 2 -1.0</_>
        <_>
          1 1 21 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 11 3 -1.0</_>
        <_>
          3 2 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 6 12 -1.0</_>
        <_>
          9 3 3 6 2.0</_>
        <_>
          12 9 3 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 2 8 -1.0</_>
        <_>
          11 3 1 4 2.0</_>
        <_>
          12 7 1 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 10 6 -1.0</_>
        <_>
          8 0 5 3 2.0</_>
        <_>
          13 3 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 18 9 -1.0</_>
        <_>
          23 2 6 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 6 3 -1.0</_>
        <_>
          11 9 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 10 -1.0</_>
        <_>
          2 2 2 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 21 3 -1.0</_>
        <_>
          10 1 7 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 3 12 6 -1.0</_>
        <_>
          25 3 6 3 2.0</_>
        <_>
          31 6 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 4 2 -1.0</_>
        <_>
          11 3 2 1 2.0</_>
        <_>
          13 4 2 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 21 6 -1.0</_>
        <_>
          15 6 7 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 6 8 -1.0</_>
        <_>
          20 5 3 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 13 6 -1.0</_>
        <_>
          5 13 13 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 18 4 -1.0</_>
        <_>
          9 8 9 2 2.0</_>
        <_>
          18 10 9 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 5 6 7 -1.0</_>
        <_>
          36 5 3 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 6 2 -1.0</_>
        <_>
          10 13 3 1 2.0</_>
        <_>
          13 14 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 5 4 -1.0</_>
        <_>
          16 10 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 2 -1.0</_>
        <_>
          2 1 18 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 6 3 -1.0</_>
        <_>
          5 2 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 8 3 -1.0</_>
        <_>
          3 4 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 24 4 -1.0</_>
        <_>
          5 4 12 2 2.0</_>
        <_>
          17 6 12 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 15 7 -1.0</_>
        <_>
          16 1 5 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 6 3 -1.0</_>
        <_>
          15 8 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 8 3 -1.0</_>
        <_>
          14 9 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 9 11 -1.0</_>
        <_>
          4 2 3 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 16 4 -1.0</_>
        <_>
          6 9 8 2 2.0</_>
        <_>
          14 11 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 2 6 -1.0</_>
        <_>
          3 4 1 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 6 6 -1.0</_>
        <_>
          17 0 2 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 15 2 -1.0</_>
        <_>
          5 15 15 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 4 6 -1.0</_>
        <_>
          6 7 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 12 9 -1.0</_>
        <_>
          16 4 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 5 6 -1.0</_>
        <_>
          11 7 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 4 6 8 -1.0</_>
        <_>
          31 4 3 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 32 3 -1.0</_>
        <_>
          21 1 16 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 2 6 -1.0</_>
        <_>
          6 9 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 8 3 -1.0</_>
        <_>
          5 3 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 3 1 -1.0</_>
        <_>
          13 2 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 2 14 -1.0</_>
        <_>
          13 1 1 7 2.0</_>
        <_>
          14 8 1 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 36 5 -1.0</_>
        <_>
          15 7 12 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 12 12 -1.0</_>
        <_>
          13 6 12 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 3 8 6 -1.0</_>
        <_>
          29 6 8 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 6 8 -1.0</_>
        <_>
          3 2 2 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 6 4 -1.0</_>
        <_>
          16 10 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 6 9 -1.0</_>
        <_>
          19 5 3 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 35 4 -1.0</_>
        <_>
          5 2 35 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 9 3 -1.0</_>
        <_>
          6 2 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 12 3 -1.0</_>
        <_>
          14 6 12 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 3 1 -1.0</_>
        <_>
          3 7 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 1 4 -1.0</_>
        <_>
          14 14 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 15 9 -1.0</_>
        <_>
          23 4 5 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 4 6 -1.0</_>
        <_>
          15 7 2 3 2.0</_>
        <_>
          17 10 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 8 4 -1.0</_>
        <_>
          7 10 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 10 12 -1.0</_>
        <_>
          4 5 10 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 2 6 12 -1.0</_>
        <_>
          28 2 2 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 12 8 -1.0</_>
        <_>
          2 8 6 4 2.0</_>
        <_>
          8 12 6 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 6 7 -1.0</_>
        <_>
          17 6 2 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 9 1 -1.0</_>
        <_>
          7 8 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 8 -1.0</_>
        <_>
          10 6 3 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 4 11 -1.0</_>
        <_>
          17 3 2 11 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 21 11 -1.0</_>
        <_>
          16 3 7 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 15 12 -1.0</_>
        <_>
          8 3 5 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 38 2 -1.0</_>
        <_>
          2 0 19 1 2.0</_>
        <_>
          21 1 19 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 19 3 -1.0</_>
        <_>
          6 10 19 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 12 3 -1.0</_>
        <_>
          12 8 12 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 5 6 -1.0</_>
        <_>
          16 5 5 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 12 6 -1.0</_>
        <_>
          8 2 6 3 2.0</_>
        <_>
          14 5 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 8 12 -1.0</_>
        <_>
          10 1 4 6 2.0</_>
        <_>
          14 7 4 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 6 4 -1.0</_>
        <_>
          13 1 3 2 2.0</_>
        <_>
          16 3 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 2 3 -1.0</_>
        <_>
          12 13 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 13 8 3 -1.0</_>
        <_>
          32 14 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 12 1 -1.0</_>
        <_>
          6 9 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 6 2 -1.0</_>
        <_>
          8 12 3 1 2.0</_>
        <_>
          11 13 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 3 6 -1.0</_>
        <_>
          17 7 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 18 6 -1.0</_>
        <_>
          16 7 9 3 2.0</_>
        <_>
          25 10 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 5 3 -1.0</_>
        <_>
          8 1 5 1 3.0</_></rects>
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
          12 0 16 7 -1.0</_>
        <_>
          20 0 8 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 5 9 6 -1.0</_>
        <_>
          28 5 3 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 8 6 2 -1.0</_>
        <_>
          24 8 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 8 2 2 -1.0</_>
        <_>
          24 8 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 16 3 -1.0</_>
        <_>
          8 11 16 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 36 5 -1.0</_>
        <_>
          16 7 12 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 24 6 -1.0</_>
        <_>
          13 7 8 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 9 3 -1.0</_>
        <_>
          12 9 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 8 6 -1.0</_>
        <_>
          10 6 8 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 3 7 -1.0</_>
        <_>
          13 2 1 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 4 6 -1.0</_>
        <_>
          7 8 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 24 1 -1.0</_>
        <_>
          9 12 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 5 -1.0</_>
        <_>
          2 5 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 16 2 -1.0</_>
        <_>
          9 12 8 1 2.0</_>
        <_>
          17 13 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 11 3 -1.0</_>
        <_>
          5 1 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 3 6 -1.0</_>
        <_>
          18 6 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 7 3 -1.0</_>
        <_>
          7 1 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 5 3 -1.0</_>
        <_>
          16 9 5 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 8 9 -1.0</_>
        <_>
          21 5 4 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 7 6 -1.0</_>
        <_>
          6 8 7 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 12 -1.0</_>
        <_>
          12 0 1 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 10 2 -1.0</_>
        <_>
          16 7 5 1 2.0</_>
        <_>
          21 8 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 16 2 -1.0</_>
        <_>
          13 5 8 1 2.0</_>
        <_>
          21 6 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 6 11 -1.0</_>
        <_>
          9 2 3 11 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 13 4 -1.0</_>
        <_>
          3 8 13 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 10 4 6 -1.0</_>
        <_>
          36 12 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 12 3 -1.0</_>
        <_>
          10 7 12 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 7 3 -1.0</_>
        <_>
          6 2 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 36 2 -1.0</_>
        <_>
          0 1 36 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 20 2 -1.0</_>
        <_>
          7 5 10 1 2.0</_>
        <_>
          17 6 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 18 3 -1.0</_>
        <_>
          10 8 18 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 14 3 -1.0</_>
        <_>
          19 8 14 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 14 9 -1.0</_>
        <_>
          4 6 14 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 3 6 -1.0</_>
        <_>
          5 7 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 3 2 -1.0</_>
        <_>
          13 14 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 7 10 6 -1.0</_>
        <_>
          30 7 5 3 2.0</_>
        <_>
          35 10 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 25 2 -1.0</_>
        <_>
          8 11 25 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 3 3 -1.0</_>
        <_>
          7 10 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 15 9 -1.0</_>
        <_>
          15 4 5 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 6 12 -1.0</_>
        <_>
          12 8 6 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 9 4 -1.0</_>
        <_>
          2 6 9 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 3 13 -1.0</_>
        <_>
          4 0 1 13 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 3 6 -1.0</_>
        <_>
          4 5 1 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 8 2 -1.0</_>
        <_>
          8 0 4 1 2.0</_>
        <_>
          12 1 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 4 2 -1.0</_>
        <_>
          10 9 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 8 7 -1.0</_>
        <_>
          11 7 4 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 2 9 -1.0</_>
        <_>
          12 3 1 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 8 9 8 -1.0</_>
        <_>
          23 8 3 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 12 10 -1.0</_>
        <_>
          21 5 4 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 8 6 -1.0</_>
        <_>
          3 3 8 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 2 4 -1.0</_>
        <_>
          9 5 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 2 9 -1.0</_>
        <_>
          0 6 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 24 4 -1.0</_>
        <_>
          17 0 12 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 6 11 -1.0</_>
        <_>
          18 2 2 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 21 15 -1.0</_>
        <_>
          5 5 21 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 14 3 2 -1.0</_>
        <_>
          22 15 3 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 34 2 -1.0</_>
        <_>
          2 14 17 1 2.0</_>
        <_>
          19 15 17 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 4 12 9 -1.0</_>
        <_>
          26 4 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 3 8 -1.0</_>
        <_>
          14 1 1 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 10 10 -1.0</_>
        <_>
          11 3 5 5 2.0</_>
        <_>
          16 8 5 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 16 6 -1.0</_>
        <_>
          6 5 8 3 2.0</_>
        <_>
          14 8 8 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 8 3 -1.0</_>
        <_>
          7 14 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 10 1 -1.0</_>
        <_>
          16 15 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 7 3 -1.0</_>
        <_>
          4 3 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 24 2 -1.0</_>
        <_>
          0 2 24 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 10 3 -1.0</_>
        <_>
          17 9 10 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 3 3 -1.0</_>
        <_>
          17 9 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 8 2 2 -1.0</_>
        <_>
          21 8 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 2 6 -1.0</_>
        <_>
          16 1 1 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 15 12 -1.0</_>
        <_>
          13 0 5 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 9 8 -1.0</_>
        <_>
          3 5 3 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 16 4 -1.0</_>
        <_>
          5 5 8 2 2.0</_>
        <_>
          13 7 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 12 -1.0</_>
        <_>
          3 0 2 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 4 7 6 -1.0</_>
        <_>
          29 7 7 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 4 3 -1.0</_>
        <_>
          7 12 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 18 3 -1.0</_>
        <_>
          17 12 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 6 8 10 -1.0</_>
        <_>
          27 6 4 5 2.0</_>
        <_>
          31 11 4 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 12 2 -1.0</_>
        <_>
          6 1 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 10 -1.0</_>
        <_>
          2 5 18 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 2 4 -1.0</_>
        <_>
          7 6 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 24 3 -1.0</_>
        <_>
          14 7 12 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 14 4 -1.0</_>
        <_>
          8 7 7 2 2.0</_>
        <_>
          15 9 7 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 6 3 -1.0</_>
        <_>
          17 7 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 6 -1.0</_>
        <_>
          0 3 1 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 6 3 -1.0</_>
        <_>
          4 4 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 8 6 -1.0</_>
        <_>
          7 10 4 3 2.0</_>
        <_>
          11 13 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 4 6 -1.0</_>
        <_>
          13 13 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 11 6 4 -1.0</_>
        <_>
          23 11 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 9 2 -1.0</_>
        <_>
          6 9 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 3 5 -1.0</_>
        <_>
          16 1 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 12 11 -1.0</_>
        <_>
          22 3 4 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 6 5 -1.0</_>
        <_>
          15 10 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 0 19 2 -1.0</_>
        <_>
          20 1 19 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 6 4 -1.0</_>
        <_>
          12 11 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 10 2 -1.0</_>
        <_>
          5 9 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 8 8 -1.0</_>
        <_>
          7 6 4 4 2.0</_>
        <_>
          11 10 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 18 3 -1.0</_>
        <_>
          21 2 18 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 9 3 -1.0</_>
        <_>
          8 9 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 16 4 -1.0</_>
        <_>
          13 1 8 2 2.0</_>
        <_>
          21 3 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 12 1 -1.0</_>
        <_>
          4 10 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 1 4 -1.0</_>
        <_>
          11 14 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 2 -1.0</_>
        <_>
          3 4 3 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 4 12 4 -1.0</_>
        <_>
          21 4 6 2 2.0</_>
        <_>
          27 6 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 4 6 8 -1.0</_>
        <_>
          31 8 6 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 23 3 -1.0</_>
        <_>
          3 11 23 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 20 13 -1.0</_>
        <_>
          17 0 10 13 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 18 7 -1.0</_>
        <_>
          16 1 6 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 19 15 -1.0</_>
        <_>
          4 6 19 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 4 2 -1.0</_>
        <_>
          10 9 4 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 11 3 -1.0</_>
        <_>
          6 4 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 8 4 6 -1.0</_>
        <_>
          32 11 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 5 6 -1.0</_>
        <_>
          5 9 5 2 3.0</_></rects>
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
          6 12 8 3 -1.0</_>
        <_>
          6 13 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 7 6 3 -1.0</_>
        <_>
          23 7 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 5 2 -1.0</_>
        <_>
          18 9 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 7 3 -1.0</_>
        <_>
          19 7 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 4 4 6 -1.0</_>
        <_>
          38 4 2 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 8 12 -1.0</_>
        <_>
          7 6 8 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 6 1 -1.0</_>
        <_>
          14 2 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 0 9 3 -1.0</_>
        <_>
          31 1 9 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 8 -1.0</_>
        <_>
          5 0 6 4 2.0</_>
        <_>
          11 4 6 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 0 3 13 -1.0</_>
        <_>
          25 0 1 13 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 12 2 -1.0</_>
        <_>
          6 0 6 1 2.0</_>
        <_>
          12 1 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 20 2 -1.0</_>
        <_>
          5 0 10 1 2.0</_>
        <_>
          15 1 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 12 2 -1.0</_>
        <_>
          16 6 6 1 2.0</_>
        <_>
          22 7 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 7 6 -1.0</_>
        <_>
          5 10 7 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 7 3 -1.0</_>
        <_>
          18 8 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 6 3 -1.0</_>
        <_>
          10 12 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 21 13 -1.0</_>
        <_>
          7 0 7 13 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 9 9 -1.0</_>
        <_>
          17 2 3 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 9 11 -1.0</_>
        <_>
          7 4 3 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 14 -1.0</_>
        <_>
          11 0 1 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 32 9 -1.0</_>
        <_>
          7 4 32 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 14 3 -1.0</_>
        <_>
          16 9 14 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 2 9 9 -1.0</_>
        <_>
          26 2 3 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 6 10 3 -1.0</_>
        <_>
          26 7 10 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 4 4 9 -1.0</_>
        <_>
          36 7 4 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 5 6 7 -1.0</_>
        <_>
          33 5 2 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 3 3 -1.0</_>
        <_>
          12 7 1 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 21 11 -1.0</_>
        <_>
          15 0 7 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 6 8 -1.0</_>
        <_>
          11 3 3 4 2.0</_>
        <_>
          14 7 3 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 5 3 6 -1.0</_>
        <_>
          35 7 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 14 6 -1.0</_>
        <_>
          8 0 7 3 2.0</_>
        <_>
          15 3 7 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 6 3 -1.0</_>
        <_>
          11 8 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 5 10 9 -1.0</_>
        <_>
          31 5 5 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 1 2 -1.0</_>
        <_>
          18 8 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 6 3 -1.0</_>
        <_>
          8 12 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 12 9 -1.0</_>
        <_>
          21 7 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 0 9 3 -1.0</_>
        <_>
          33 0 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 14 2 -1.0</_>
        <_>
          17 9 7 1 2.0</_>
        <_>
          24 10 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 1 3 -1.0</_>
        <_>
          7 3 1 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 30 4 -1.0</_>
        <_>
          1 3 15 2 2.0</_>
        <_>
          16 5 15 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 15 8 -1.0</_>
        <_>
          15 8 5 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 3 10 -1.0</_>
        <_>
          4 2 1 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 12 4 -1.0</_>
        <_>
          11 9 6 2 2.0</_>
        <_>
          17 11 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 12 5 2 -1.0</_>
        <_>
          22 13 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 25 2 -1.0</_>
        <_>
          4 12 25 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 24 14 -1.0</_>
        <_>
          11 0 8 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 6 6 -1.0</_>
        <_>
          14 9 2 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 3 9 -1.0</_>
        <_>
          2 3 1 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 4 6 -1.0</_>
        <_>
          7 7 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 13 9 2 -1.0</_>
        <_>
          31 14 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 1 10 -1.0</_>
        <_>
          0 8 1 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 10 3 -1.0</_>
        <_>
          16 11 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 5 6 -1.0</_>
        <_>
          9 12 5 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 3 6 9 -1.0</_>
        <_>
          37 3 3 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 3 8 -1.0</_>
        <_>
          9 4 1 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 5 3 6 -1.0</_>
        <_>
          37 7 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 22 2 -1.0</_>
        <_>
          14 1 11 1 2.0</_>
        <_>
          25 2 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 2 8 8 -1.0</_>
        <_>
          29 2 4 4 2.0</_>
        <_>
          33 6 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 33 4 -1.0</_>
        <_>
          17 6 11 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 3 8 8 -1.0</_>
        <_>
          30 3 4 4 2.0</_>
        <_>
          34 7 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 22 2 -1.0</_>
        <_>
          8 11 22 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 6 6 -1.0</_>
        <_>
          9 9 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 4 9 6 -1.0</_>
        <_>
          24 4 3 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 2 6 8 -1.0</_>
        <_>
          30 6 6 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 2 4 3 -1.0</_>
        <_>
          37 2 2 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 4 12 -1.0</_>
        <_>
          12 3 2 12 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 16 2 -1.0</_>
        <_>
          13 4 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 22 15 -1.0</_>
        <_>
          4 5 22 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 5 2 3 -1.0</_>
        <_>
          32 6 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 16 1 -1.0</_>
        <_>
          8 14 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 22 2 -1.0</_>
        <_>
          3 7 11 1 2.0</_>
        <_>
          14 8 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 6 6 -1.0</_>
        <_>
          18 6 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 12 3 -1.0</_>
        <_>
          10 12 12 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 7 2 5 -1.0</_>
        <_>
          37 7 1 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 4 7 -1.0</_>
        <_>
          19 6 2 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 2 6 -1.0</_>
        <_>
          15 2 1 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 18 2 -1.0</_>
        <_>
          4 10 9 1 2.0</_>
        <_>
          13 11 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 4 3 -1.0</_>
        <_>
          11 13 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 2 4 -1.0</_>
        <_>
          5 6 2 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 3 12 9 -1.0</_>
        <_>
          25 3 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 2 12 -1.0</_>
        <_>
          11 2 1 6 2.0</_>
        <_>
          12 8 1 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 8 2 -1.0</_>
        <_>
          7 1 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 3 -1.0</_>
        <_>
          10 1 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 18 4 -1.0</_>
        <_>
          0 11 9 2 2.0</_>
        <_>
          9 13 9 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 13 12 2 -1.0</_>
        <_>
          21 13 6 1 2.0</_>
        <_>
          27 14 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 8 6 1 -1.0</_>
        <_>
          32 8 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 12 2 -1.0</_>
        <_>
          6 13 6 1 2.0</_>
        <_>
          12 14 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 2 3 -1.0</_>
        <_>
          10 14 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 10 8 -1.0</_>
        <_>
          20 2 5 8 2.0</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
