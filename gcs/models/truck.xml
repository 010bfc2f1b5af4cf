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
  <stageNum>13</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.471446753e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -1.204449236e-01</internalNodes>
          <leafValues>
            6.125461459e-01 -4.195450842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -1.494497992e-02</internalNodes>
          <leafValues>
            -7.933490872e-01 2.450345457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 1.619623601e-02</internalNodes>
          <leafValues>
            1.786552072e-01 -8.220615983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 8.222184144e-03</internalNodes>
          <leafValues>
            -2.620721459e-01 5.895502567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -5.309716798e-03</internalNodes>
          <leafValues>
            -7.969153523e-01 1.717488915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 6.853397004e-03</internalNodes>
          <leafValues>
            -2.530957460e-01 5.151638985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 7.487157825e-03</internalNodes>
          <leafValues>
            2.008853108e-01 -5.545753241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -1.608133782e-03</internalNodes>
          <leafValues>
            4.813689590e-01 -2.081733048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -6.435336173e-02</internalNodes>
          <leafValues>
            7.408265471e-01 -1.406903118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -1.042965427e-02</internalNodes>
          <leafValues>
            5.410464406e-01 -1.624121964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 2.704394981e-02</internalNodes>
          <leafValues>
            1.116934419e-01 -8.714804649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -1.586370543e-02</internalNodes>
          <leafValues>
            5.192582607e-01 -1.988617480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -1.470607473e-03</internalNodes>
          <leafValues>
            5.248107314e-01 -1.536877453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 5.965269636e-03</internalNodes>
          <leafValues>
            -1.551222950e-01 6.574198008e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.362392902e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 14 -1.274888515e-01</internalNodes>
          <leafValues>
            5.638906360e-01 -3.654717803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 1.970640942e-02</internalNodes>
          <leafValues>
            -2.857108116e-01 4.882811904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 1.158610918e-02</internalNodes>
          <leafValues>
            1.888589114e-01 -7.573240399e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -4.921869189e-02</internalNodes>
          <leafValues>
            6.096436977e-01 -1.988192201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -2.081527142e-03</internalNodes>
          <leafValues>
            -7.882760167e-01 1.441487223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -5.632774532e-02</internalNodes>
          <leafValues>
            5.345478058e-01 -2.350291908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -8.009796962e-03</internalNodes>
          <leafValues>
            4.170015454e-01 -2.958549261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 2.414559480e-03</internalNodes>
          <leafValues>
            -1.195023432e-01 5.851693749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -7.340456825e-03</internalNodes>
          <leafValues>
            6.122612953e-01 -2.060142457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -9.596827440e-03</internalNodes>
          <leafValues>
            -6.410745978e-01 1.396766901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 1.382653695e-02</internalNodes>
          <leafValues>
            1.082857922e-01 -8.565259576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -6.062731612e-03</internalNodes>
          <leafValues>
            5.397895575e-01 -1.851861328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 2.297192113e-03</internalNodes>
          <leafValues>
            -1.754455268e-01 4.909154177e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 2.028416470e-02</internalNodes>
          <leafValues>
            -1.503483504e-01 5.040891171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -9.306180477e-02</internalNodes>
          <leafValues>
            7.234182954e-01 -1.213395521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 7.212852128e-03</internalNodes>
          <leafValues>
            1.365968138e-01 -6.923366189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -1.506882813e-02</internalNodes>
          <leafValues>
            -8.669299483e-01 6.873106956e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -1.084894780e-02</internalNodes>
          <leafValues>
            4.856790006e-01 -1.431370229e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.194417596e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 31 -7.967948169e-02</internalNodes>
          <leafValues>
            5.304799080e-01 -3.327908814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -3.767598188e-03</internalNodes>
          <leafValues>
            -6.637930274e-01 1.929786652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -7.640945911e-02</internalNodes>
          <leafValues>
            6.874358654e-01 -1.793456227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -1.190328691e-02</internalNodes>
          <leafValues>
            2.853904665e-01 -3.413547575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -6.502483040e-03</internalNodes>
          <leafValues>
            -7.529144287e-01 1.457116455e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -3.452292178e-03</internalNodes>
          <leafValues>
            -6.531029940e-01 1.212717369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 5.065334961e-03</internalNodes>
          <leafValues>
            1.320591122e-01 -7.107253075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 1.901500672e-02</internalNodes>
          <leafValues>
            9.892071784e-02 -7.255628705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -5.505734123e-03</internalNodes>
          <leafValues>
            5.188832283e-01 -1.988707483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -1.172730792e-02</internalNodes>
          <leafValues>
            6.522769928e-01 -1.609761119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 7.902644575e-03</internalNodes>
          <leafValues>
            -1.092698947e-01 5.484043360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 6.226540543e-03</internalNodes>
          <leafValues>
            -1.483231485e-01 4.910320342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -2.803654224e-02</internalNodes>
          <leafValues>
            -9.010218978e-01 9.999835491e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -2.721777000e-02</internalNodes>
          <leafValues>
            3.916971087e-01 -2.044242173e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 2.908767201e-03</internalNodes>
          <leafValues>
            -2.775515616e-01 3.932663500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 1.662486419e-02</internalNodes>
          <leafValues>
            1.124313623e-01 -7.927492857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 6.706321612e-03</internalNodes>
          <leafValues>
            1.695565730e-01 -4.128964841e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.406442642e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 47 1.829417190e-03</internalNodes>
          <leafValues>
            -4.285714328e-01 3.193717301e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.020893455e-01</internalNodes>
          <leafValues>
            4.852454364e-01 -2.860332727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -1.298193587e-03</internalNodes>
          <leafValues>
            -7.509136200e-01 1.585174054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 2.468123566e-03</internalNodes>
          <leafValues>
            1.861981750e-01 -6.056794524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 2.000557957e-03</internalNodes>
          <leafValues>
            -2.714917958e-01 3.783863783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 1.052420773e-02</internalNodes>
          <leafValues>
            7.822122425e-02 -7.943423390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 3.121495713e-03</internalNodes>
          <leafValues>
            -2.614051402e-01 3.851330578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -1.244467869e-02</internalNodes>
          <leafValues>
            -8.308375478e-01 1.086119413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -2.676193789e-02</internalNodes>
          <leafValues>
            3.643358052e-01 -2.335522771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 6.395026110e-03</internalNodes>
          <leafValues>
            -1.483955383e-01 6.962788701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -7.933061570e-03</internalNodes>
          <leafValues>
            5.277353525e-01 -1.481730491e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 3.540172707e-03</internalNodes>
          <leafValues>
            -1.612322479e-01 4.600451887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 1.747837663e-02</internalNodes>
          <leafValues>
            1.103268564e-01 -8.978154659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -4.516825080e-03</internalNodes>
          <leafValues>
            4.660806358e-01 -1.727657616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -3.769301111e-03</internalNodes>
          <leafValues>
            2.840900421e-01 -2.814700305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 1.044273563e-02</internalNodes>
          <leafValues>
            1.662869453e-01 -5.604037642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 2.805345226e-03</internalNodes>
          <leafValues>
            -2.907367051e-01 3.071390688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -3.580055782e-04</internalNodes>
          <leafValues>
            3.858968318e-01 -2.191359103e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-1.404506803e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 65 9.965829551e-03</internalNodes>
          <leafValues>
            -4.143775702e-01 3.097422421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -1.758028986e-03</internalNodes>
          <leafValues>
            -6.267475486e-01 1.710301936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -1.010908862e-03</internalNodes>
          <leafValues>
            -6.070117354e-01 1.921636760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 1.563382335e-03</internalNodes>
          <leafValues>
            1.773902625e-01 -5.018920302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 3.549804911e-02</internalNodes>
          <leafValues>
            -2.085951865e-01 4.714011252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.152968220e-02</internalNodes>
          <leafValues>
            1.041041836e-01 -7.744066119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -7.728234865e-03</internalNodes>
          <leafValues>
            4.771716595e-01 -1.794860363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -5.439649895e-02</internalNodes>
          <leafValues>
            4.439216852e-01 -1.673398465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 6.422622129e-03</internalNodes>
          <leafValues>
            -2.240440547e-01 4.572159946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -4.086460453e-03</internalNodes>
          <leafValues>
            -6.686587930e-01 1.201770380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 1.988913678e-02</internalNodes>
          <leafValues>
            -1.468853652e-01 5.902696848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 2.676995937e-03</internalNodes>
          <leafValues>
            -2.284281403e-01 3.591368198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -1.507776696e-02</internalNodes>
          <leafValues>
            2.980834544e-01 -2.339320630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -1.738994196e-02</internalNodes>
          <leafValues>
            3.782141209e-01 -1.762491167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -3.885840299e-03</internalNodes>
          <leafValues>
            3.241641223e-01 -2.191429585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 2.767066658e-02</internalNodes>
          <leafValues>
            8.212967962e-02 -9.508769512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 1.682105102e-02</internalNodes>
          <leafValues>
            1.008068621e-01 -5.510789156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -2.583536552e-04</internalNodes>
          <leafValues>
            -5.919149518e-01 1.160594448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -1.390860532e-03</internalNodes>
          <leafValues>
            -4.732572436e-01 1.357789934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 3.898603609e-03</internalNodes>
          <leafValues>
            -1.889625341e-01 3.841077089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 6.968722679e-03</internalNodes>
          <leafValues>
            -1.253457218e-01 4.939135015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 1.338429004e-02</internalNodes>
          <leafValues>
            9.689550102e-02 -6.373505592e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.189340115e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 86 6.510342658e-02</internalNodes>
          <leafValues>
            -1.921931803e-01 5.946775675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -4.692504182e-02</internalNodes>
          <leafValues>
            3.417291939e-01 -2.741350830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -7.793260273e-03</internalNodes>
          <leafValues>
            5.035306215e-01 -1.614496559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 8.011268452e-03</internalNodes>
          <leafValues>
            -1.691497713e-01 5.702866912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -7.962336391e-02</internalNodes>
          <leafValues>
            4.425416589e-01 -1.850533932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -1.073277891e-01</internalNodes>
          <leafValues>
            7.720720172e-01 -1.242210269e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 4.720214754e-03</internalNodes>
          <leafValues>
            1.767668724e-01 -5.883727670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 8.252555504e-03</internalNodes>
          <leafValues>
            7.966584712e-02 -7.882774472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -6.764459424e-03</internalNodes>
          <leafValues>
            4.125925899e-01 -1.952784061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 4.157530610e-03</internalNodes>
          <leafValues>
            -1.544380635e-01 4.847848117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.887848368e-03</internalNodes>
          <leafValues>
            -6.779319048e-01 1.148245186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -2.780284733e-03</internalNodes>
          <leafValues>
            4.809586108e-01 -1.633103937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -2.061265055e-03</internalNodes>
          <leafValues>
            -5.364754200e-01 1.485976875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 7.309569046e-03</internalNodes>
          <leafValues>
            6.607718021e-02 -9.230533838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 1.566483639e-02</internalNodes>
          <leafValues>
            -2.667217851e-01 2.320071757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -8.741205558e-03</internalNodes>
          <leafValues>
            -4.273518026e-01 1.382884085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 6.001969334e-03</internalNodes>
          <leafValues>
            -9.337578714e-02 6.652797461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -1.788181812e-02</internalNodes>
          <leafValues>
            -9.487676620e-01 7.669922709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -5.477447063e-03</internalNodes>
          <leafValues>
            3.590170145e-01 -1.949033439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 2.701016068e-01</internalNodes>
          <leafValues>
            7.062824816e-02 -9.468052983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -3.555667819e-03</internalNodes>
          <leafValues>
            4.016443193e-01 -1.538541317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 9.213053621e-03</internalNodes>
          <leafValues>
            7.336870581e-02 -9.229784608e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -8.454305353e-04</internalNodes>
          <leafValues>
            3.293566108e-01 -1.723429710e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-1.291299224e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 108 4.982954357e-03</internalNodes>
          <leafValues>
            -2.633796930e-01 3.841426075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 6.380962674e-03</internalNodes>
          <leafValues>
            -3.382013440e-01 3.215585053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -3.400950227e-03</internalNodes>
          <leafValues>
            -6.901152730e-01 1.248824671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 1.525689382e-03</internalNodes>
          <leafValues>
            -1.894007623e-01 4.353037775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 7.900919300e-04</internalNodes>
          <leafValues>
            -3.117428720e-01 3.027597964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -7.131554931e-02</internalNodes>
          <leafValues>
            3.826436400e-01 -2.612349093e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -8.781147189e-03</internalNodes>
          <leafValues>
            5.703726411e-01 -1.932259202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -3.860733658e-02</internalNodes>
          <leafValues>
            4.458166361e-01 -1.573164612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 7.721392438e-03</internalNodes>
          <leafValues>
            1.255393326e-01 -5.726637840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -4.631506279e-03</internalNodes>
          <leafValues>
            3.214425743e-01 -2.246526182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -2.294611372e-02</internalNodes>
          <leafValues>
            5.218610764e-01 -1.405807287e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 7.133772131e-03</internalNodes>
          <leafValues>
            -1.390644908e-01 4.529508054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 4.467336927e-03</internalNodes>
          <leafValues>
            7.371290773e-02 -9.307153821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 2.273804545e-01</internalNodes>
          <leafValues>
            -9.004010260e-02 8.653919697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 6.386947352e-04</internalNodes>
          <leafValues>
            1.390410960e-01 -4.625733793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -7.385308854e-04</internalNodes>
          <leafValues>
            -5.400345325e-01 1.275710464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -2.460378036e-02</internalNodes>
          <leafValues>
            3.425565958e-01 -1.854956299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 9.436334483e-03</internalNodes>
          <leafValues>
            -1.497821361e-01 4.028968811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 2.956184559e-03</internalNodes>
          <leafValues>
            -1.556886286e-01 4.523467422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 7.741415873e-03</internalNodes>
          <leafValues>
            6.295557320e-02 -8.641926050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 2.984581981e-03</internalNodes>
          <leafValues>
            -3.122980297e-01 1.950029880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -4.063294828e-02</internalNodes>
          <leafValues>
            4.779814780e-01 -1.136985198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 3.784956038e-02</internalNodes>
          <leafValues>
            -1.114444137e-01 5.701044798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -1.758642495e-03</internalNodes>
          <leafValues>
            2.701742351e-01 -1.860812157e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.289121747e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 129 3.791288435e-01</internalNodes>
          <leafValues>
            -1.836877018e-01 4.659593403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -3.512093425e-02</internalNodes>
          <leafValues>
            3.731158376e-01 -2.073423862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 4.969819449e-03</internalNodes>
          <leafValues>
            -2.203496248e-01 4.617551565e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 7.102682721e-04</internalNodes>
          <leafValues>
            -2.656050026e-01 2.909078896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -9.645367041e-03</internalNodes>
          <leafValues>
            -7.974234223e-01 1.008709446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 9.445368312e-03</internalNodes>
          <leafValues>
            1.022774652e-01 -6.484026909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 1.656335965e-02</internalNodes>
          <leafValues>
            -1.588564962e-01 4.550645351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -2.717513125e-03</internalNodes>
          <leafValues>
            -5.878075957e-01 1.215228140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -1.087340759e-03</internalNodes>
          <leafValues>
            -4.016519785e-01 1.389563978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 9.982432239e-04</internalNodes>
          <leafValues>
            1.365160644e-01 -4.830026627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -3.607531637e-02</internalNodes>
          <leafValues>
            2.565302849e-01 -2.271907181e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -1.110885851e-02</internalNodes>
          <leafValues>
            -7.812031507e-01 1.062233746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -4.780742805e-03</internalNodes>
          <leafValues>
            3.479058444e-01 -1.638674289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 5.104556680e-03</internalNodes>
          <leafValues>
            -1.800373793e-01 4.076745212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -2.927061170e-03</internalNodes>
          <leafValues>
            4.462291002e-01 -1.133714095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -1.837957534e-04</internalNodes>
          <leafValues>
            -3.955974877e-01 1.516565830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 7.851522416e-03</internalNodes>
          <leafValues>
            5.879700556e-02 -9.018002152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -3.129751887e-03</internalNodes>
          <leafValues>
            -6.209782362e-01 6.950511038e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 4.214674700e-03</internalNodes>
          <leafValues>
            -1.515812576e-01 3.918540776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 8.008796722e-03</internalNodes>
          <leafValues>
            -1.333966851e-01 4.580952227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -9.039982222e-03</internalNodes>
          <leafValues>
            -6.459925175e-01 8.547075838e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -1.413497259e-03</internalNodes>
          <leafValues>
            2.995642722e-01 -1.861011684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -3.865153342e-02</internalNodes>
          <leafValues>
            -7.365204096e-01 9.458341449e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -8.380230516e-02</internalNodes>
          <leafValues>
            8.128084540e-01 -8.881580830e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 6.434561685e-03</internalNodes>
          <leafValues>
            8.876237273e-02 -8.041968942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -3.008344676e-03</internalNodes>
          <leafValues>
            2.797206640e-01 -1.962700337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 2.441065758e-02</internalNodes>
          <leafValues>
            6.602340192e-02 -7.405837178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 1.040126830e-01</internalNodes>
          <leafValues>
            5.343599245e-02 -7.635712028e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>30</maxWeakCount>
      <stageThreshold>-1.205728292e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 155 -1.667424105e-02</internalNodes>
          <leafValues>
            3.337022662e-01 -2.749657929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -2.189018577e-02</internalNodes>
          <leafValues>
            5.527924299e-01 -1.338585317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 3.275773488e-03</internalNodes>
          <leafValues>
            -2.093421668e-01 3.960521221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 2.126157749e-03</internalNodes>
          <leafValues>
            1.525676996e-01 -6.076070070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -1.518433215e-03</internalNodes>
          <leafValues>
            -5.555281043e-01 1.209153831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 1.510930248e-03</internalNodes>
          <leafValues>
            1.519249231e-01 -4.573028684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 4.260178655e-03</internalNodes>
          <leafValues>
            -3.416220546e-01 1.762277484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -5.015939474e-02</internalNodes>
          <leafValues>
            3.136467934e-01 -1.886783391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 9.910224006e-03</internalNodes>
          <leafValues>
            -1.747533828e-01 4.263221323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 1.447832398e-02</internalNodes>
          <leafValues>
            -2.970523238e-01 2.231980264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -8.914936334e-03</internalNodes>
          <leafValues>
            3.325623870e-01 -1.767524779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 1.514921710e-02</internalNodes>
          <leafValues>
            6.916920096e-02 -7.489362955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -1.259245910e-02</internalNodes>
          <leafValues>
            4.237655997e-01 -1.322523206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -4.957737029e-02</internalNodes>
          <leafValues>
            2.844983339e-01 -1.917135864e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -3.206655383e-03</internalNodes>
          <leafValues>
            -6.555563807e-01 6.569670886e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -5.380620714e-03</internalNodes>
          <leafValues>
            4.456020892e-01 -1.257742196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -2.210236937e-01</internalNodes>
          <leafValues>
            4.247168303e-01 -1.396725625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -4.768242594e-03</internalNodes>
          <leafValues>
            -7.080180049e-01 9.180236608e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -1.443680003e-02</internalNodes>
          <leafValues>
            -4.172325134e-01 1.140803173e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 3.053414635e-03</internalNodes>
          <leafValues>
            -1.677688360e-01 3.034719527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 4.663432948e-03</internalNodes>
          <leafValues>
            -1.302320510e-01 4.103727341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 3.119384125e-02</internalNodes>
          <leafValues>
            5.569255352e-02 -7.392935157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 9.956844151e-03</internalNodes>
          <leafValues>
            6.546192616e-02 -6.571244597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 8.751421119e-04</internalNodes>
          <leafValues>
            9.761404246e-02 -4.677580893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 2.182104159e-03</internalNodes>
          <leafValues>
            -1.753509343e-01 2.678497732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 4.570184276e-03</internalNodes>
          <leafValues>
            -1.395052075e-01 3.335566223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 4.515786655e-03</internalNodes>
          <leafValues>
            -1.053576544e-01 4.492644966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -6.108390633e-03</internalNodes>
          <leafValues>
            4.466113150e-01 -1.079714745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -1.246963395e-03</internalNodes>
          <leafValues>
            -5.721170902e-01 9.087958187e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 1.021969691e-01</internalNodes>
          <leafValues>
            -8.067214489e-02 6.270443201e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-1.233065009e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 182 2.479555830e-02</internalNodes>
          <leafValues>
            -1.637653112e-01 5.657015443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -3.515156917e-03</internalNodes>
          <leafValues>
            -7.634026408e-01 1.014266163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -1.883123070e-02</internalNodes>
          <leafValues>
            -6.763153076e-01 1.146885157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 1.853118464e-02</internalNodes>
          <leafValues>
            -2.603274882e-01 2.909189761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -2.841992537e-03</internalNodes>
          <leafValues>
            2.498671412e-01 -2.992031276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 1.453147619e-03</internalNodes>
          <leafValues>
            -2.403577715e-01 2.824590504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 4.771837266e-04</internalNodes>
          <leafValues>
            -3.066940606e-01 2.607974410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 7.448512129e-03</internalNodes>
          <leafValues>
            9.632813931e-02 -6.553571820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -2.863475680e-02</internalNodes>
          <leafValues>
            3.865535259e-01 -1.763167977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 1.483435836e-02</internalNodes>
          <leafValues>
            8.989707381e-02 -8.222612739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -2.146048471e-02</internalNodes>
          <leafValues>
            2.181677818e-01 -2.441922128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 4.247874022e-03</internalNodes>
          <leafValues>
            -2.076964080e-01 3.134275973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -2.319197357e-01</internalNodes>
          <leafValues>
            3.936689198e-01 -1.300654560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -3.852420254e-03</internalNodes>
          <leafValues>
            4.289369881e-01 -1.278436631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -4.018401378e-04</internalNodes>
          <leafValues>
            -3.849272132e-01 1.382942200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -4.624698311e-03</internalNodes>
          <leafValues>
            3.462595046e-01 -1.493698806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 6.025546230e-03</internalNodes>
          <leafValues>
            -1.352181882e-01 5.028657317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 1.768013835e-02</internalNodes>
          <leafValues>
            8.055839688e-02 -7.840412259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 7.560335100e-03</internalNodes>
          <leafValues>
            -1.649657637e-01 3.428009450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -7.711386681e-02</internalNodes>
          <leafValues>
            7.167847753e-01 -6.641969830e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -3.170673503e-03</internalNodes>
          <leafValues>
            2.731004953e-01 -2.598011494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -1.544948202e-02</internalNodes>
          <leafValues>
            3.840134740e-01 -1.618687212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -2.411015797e-03</internalNodes>
          <leafValues>
            3.055354357e-01 -1.556048244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -3.335861117e-02</internalNodes>
          <leafValues>
            -7.977173924e-01 6.844817102e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -2.759827767e-03</internalNodes>
          <leafValues>
            -5.462952256e-01 8.099930733e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 1.139657013e-02</internalNodes>
          <leafValues>
            -1.097318679e-01 4.649399221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -1.199519634e-02</internalNodes>
          <leafValues>
            -4.995608330e-01 1.063674614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 6.304747425e-03</internalNodes>
          <leafValues>
            -1.409109384e-01 3.965786695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 2.932626987e-03</internalNodes>
          <leafValues>
            1.069512218e-01 -4.663873017e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-1.041413784e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 207 2.848260570e-03</internalNodes>
          <leafValues>
            -2.994475067e-01 3.103117645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 6.028233096e-02</internalNodes>
          <leafValues>
            -1.545878351e-01 4.684274793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 1.021599397e-03</internalNodes>
          <leafValues>
            -2.115158588e-01 3.259224296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 2.360023558e-03</internalNodes>
          <leafValues>
            -1.921578348e-01 3.267945945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 3.809642512e-03</internalNodes>
          <leafValues>
            -1.554199904e-01 3.527046144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -1.237213332e-02</internalNodes>
          <leafValues>
            -7.162786722e-01 8.926060796e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -9.523057379e-04</internalNodes>
          <leafValues>
            3.191139400e-01 -1.793197840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -4.309990443e-03</internalNodes>
          <leafValues>
            -5.944972038e-01 8.749740571e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 3.909165040e-03</internalNodes>
          <leafValues>
            1.377532482e-01 -4.513864219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 4.127504770e-03</internalNodes>
          <leafValues>
            5.787265301e-02 -7.183437943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -5.748928525e-03</internalNodes>
          <leafValues>
            4.161958396e-01 -1.388667822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -2.836123109e-03</internalNodes>
          <leafValues>
            -4.390681684e-01 1.306790709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 2.220336755e-04</internalNodes>
          <leafValues>
            1.293011606e-01 -4.370633662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -1.540637168e-04</internalNodes>
          <leafValues>
            -4.636691511e-01 1.373139769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 3.438355634e-03</internalNodes>
          <leafValues>
            -1.411442161e-01 3.712782860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 8.423897438e-03</internalNodes>
          <leafValues>
            1.437859386e-01 -3.814997971e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 1.210859278e-03</internalNodes>
          <leafValues>
            -2.169611156e-01 2.107058614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 3.593169451e-01</internalNodes>
          <leafValues>
            -1.372400075e-01 3.738843203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 1.069024950e-02</internalNodes>
          <leafValues>
            1.319078952e-01 -3.982498348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 9.177194908e-03</internalNodes>
          <leafValues>
            -1.649184674e-01 3.631893396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -2.029676735e-02</internalNodes>
          <leafValues>
            3.003507555e-01 -1.566739529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 -3.962964751e-03</internalNodes>
          <leafValues>
            4.534310997e-01 -9.393548965e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 1.805424457e-03</internalNodes>
          <leafValues>
            -2.120714486e-01 2.066881806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -9.236179292e-02</internalNodes>
          <leafValues>
            4.016605020e-01 -1.453004926e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -2.314638495e-01</internalNodes>
          <leafValues>
            6.628320217e-01 -8.109506220e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -2.808794845e-03</internalNodes>
          <leafValues>
            3.456099033e-01 -1.111788973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 8.744826913e-02</internalNodes>
          <leafValues>
            6.290099025e-02 -7.503198385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 5.583383143e-03</internalNodes>
          <leafValues>
            6.777454168e-02 -5.335535407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -7.421006449e-03</internalNodes>
          <leafValues>
            4.101280570e-01 -1.258357316e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>33</maxWeakCount>
      <stageThreshold>-9.166324735e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 234 2.114612609e-03</internalNodes>
          <leafValues>
            5.371900648e-02 5.783898234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 4.359991290e-04</internalNodes>
          <leafValues>
            2.256829590e-01 -3.391385376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -4.456951469e-02</internalNodes>
          <leafValues>
            4.187641740e-01 -1.593578160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -9.765844792e-03</internalNodes>
          <leafValues>
            2.627266049e-01 -2.513306141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 7.707681973e-03</internalNodes>
          <leafValues>
            -2.017515898e-01 3.501142263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -2.101686224e-02</internalNodes>
          <leafValues>
            4.625082314e-01 -1.010657027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 2.671469236e-03</internalNodes>
          <leafValues>
            1.324059963e-01 -4.534974098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 1.572141796e-02</internalNodes>
          <leafValues>
            -1.107310653e-01 4.884298146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.428418979e-02</internalNodes>
          <leafValues>
            6.297893822e-02 -8.508470058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 2.394153737e-03</internalNodes>
          <leafValues>
            -1.669193804e-01 3.104338646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -8.006473654e-04</internalNodes>
          <leafValues>
            -4.243292511e-01 1.181135923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 5.552986637e-03</internalNodes>
          <leafValues>
            -1.536853760e-01 3.404766023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -6.033232203e-04</internalNodes>
          <leafValues>
            3.856615424e-01 -1.428045034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 9.578856826e-02</internalNodes>
          <leafValues>
            -7.522766292e-02 6.614235640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -1.101792557e-03</internalNodes>
          <leafValues>
            2.088946849e-01 -3.465631306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 6.490420550e-03</internalNodes>
          <leafValues>
            -1.020369083e-01 4.882175922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -3.923766315e-03</internalNodes>
          <leafValues>
            -7.029917240e-01 7.573038340e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 -5.249586888e-03</internalNodes>
          <leafValues>
            4.592376351e-01 -1.260407269e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -1.642099116e-03</internalNodes>
          <leafValues>
            -6.685619950e-01 8.361130208e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -1.634965185e-03</internalNodes>
          <leafValues>
            -4.521993399e-01 1.008046642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -7.281247061e-03</internalNodes>
          <leafValues>
            4.050958753e-01 -1.363614053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -5.729718134e-03</internalNodes>
          <leafValues>
            6.147892475e-01 -8.016862720e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -1.166632026e-01</internalNodes>
          <leafValues>
            5.951822400e-01 -6.960520148e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 1.041636243e-02</internalNodes>
          <leafValues>
            -1.391652226e-01 3.445565104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -3.890237212e-02</internalNodes>
          <leafValues>
            3.000982106e-01 -1.866869628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 2.949744230e-04</internalNodes>
          <leafValues>
            1.356143653e-01 -3.636598289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 1.222243183e-03</internalNodes>
          <leafValues>
            -2.460659593e-01 1.849913001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 4.712191410e-03</internalNodes>
          <leafValues>
            -1.900772899e-01 2.489498407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -4.831554741e-02</internalNodes>
          <leafValues>
            -8.539813161e-01 5.789318308e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 5.499542691e-03</internalNodes>
          <leafValues>
            -1.753966510e-01 3.375026584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 1.340582268e-03</internalNodes>
          <leafValues>
            -1.572898030e-01 3.221363425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 3.327038605e-03</internalNodes>
          <leafValues>
            7.168544084e-02 -7.265875340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -1.386663597e-02</internalNodes>
          <leafValues>
            2.498237044e-01 -2.073870003e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-3.256829083e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 262 9.364449419e-03</internalNodes>
          <leafValues>
            6.780159473e-01 -8.095238209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 4.679068178e-02</internalNodes>
          <leafValues>
            -1.059966832e-01 5.072588325e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 1.305580698e-02</internalNodes>
          <leafValues>
            -2.419298738e-01 3.262167871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -3.884663805e-03</internalNodes>
          <leafValues>
            2.687056065e-01 -2.536253929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -2.368221059e-03</internalNodes>
          <leafValues>
            5.619564652e-01 -1.640906334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 8.374125697e-03</internalNodes>
          <leafValues>
            1.202687025e-01 -6.341021061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 1.999181462e-03</internalNodes>
          <leafValues>
            -1.552318633e-01 3.978356123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 -1.771114022e-02</internalNodes>
          <leafValues>
            7.461550832e-01 -9.392195195e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 2.191064879e-03</internalNodes>
          <leafValues>
            1.310732961e-01 -5.053822398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 -7.521120133e-04</internalNodes>
          <leafValues>
            -4.802568853e-01 1.194591001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 4.973434843e-03</internalNodes>
          <leafValues>
            1.190472543e-01 -5.140227675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 5.309540778e-02</internalNodes>
          <leafValues>
            -8.262415975e-02 7.809219360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 1.553652063e-02</internalNodes>
          <leafValues>
            -1.086408272e-01 4.493450224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -8.877746761e-03</internalNodes>
          <leafValues>
            4.432151020e-01 -1.546610892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -7.283651503e-04</internalNodes>
          <leafValues>
            -3.616756499e-01 1.832445711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -3.580863588e-03</internalNodes>
          <leafValues>
            4.262782335e-01 -1.449133456e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 4.048534669e-03</internalNodes>
          <leafValues>
            -1.506837904e-01 3.818493783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -1.255286625e-03</internalNodes>
          <leafValues>
            -7.247270942e-01 9.964288026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 6.425675005e-03</internalNodes>
          <leafValues>
            -1.385659277e-01 4.256301224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -8.867414668e-03</internalNodes>
          <leafValues>
            4.089450240e-01 -1.382928342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -3.365224402e-04</internalNodes>
          <leafValues>
            -3.510283828e-01 1.642688662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 2.924588043e-04</internalNodes>
          <leafValues>
            1.085647196e-01 -5.140432119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -2.234894410e-02</internalNodes>
          <leafValues>
            -7.270472646e-01 6.945902854e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 5.524680950e-03</internalNodes>
          <leafValues>
            1.048297212e-01 -5.313195586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 1.658709021e-03</internalNodes>
          <leafValues>
            9.095717967e-02 -5.221773386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 1.226938143e-02</internalNodes>
          <leafValues>
            -2.443597317e-01 2.257580906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -3.432019055e-02</internalNodes>
          <leafValues>
            3.591353297e-01 -1.784905642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 -1.083355397e-03</internalNodes>
          <leafValues>
            3.625052273e-01 -1.581459343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 1.204102486e-02</internalNodes>
          <leafValues>
            -1.604604721e-01 3.546585441e-01</leafValues></_>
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
          11 5 18 4 -1.0</_>
        <_>
          17 5 6 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 12 7 -1.0</_>
        <_>
          18 5 4 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 18 2 -1.0</_>
        <_>
          13 2 18 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 8 3 -1.0</_>
        <_>
          20 6 4 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 3 6 8 -1.0</_>
        <_>
          36 3 2 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 12 3 -1.0</_>
        <_>
          21 6 6 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 3 3 -1.0</_>
        <_>
          21 2 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 0 9 14 -1.0</_>
        <_>
          36 0 3 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 3 6 8 -1.0</_>
        <_>
          30 3 2 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 12 8 -1.0</_>
        <_>
          17 3 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 2 6 10 -1.0</_>
        <_>
          32 2 2 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 3 -1.0</_>
        <_>
          18 12 2 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 8 3 -1.0</_>
        <_>
          11 12 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 26 9 -1.0</_>
        <_>
          30 2 13 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 6 -1.0</_>
        <_>
          0 0 10 3 2.0</_>
        <_>
          10 3 10 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 9 9 -1.0</_>
        <_>
          21 3 3 9 3.0</_></rects>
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
          16 7 12 1 -1.0</_>
        <_>
          20 7 4 1 3.0</_></rects>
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
          28 5 9 3 -1.0</_>
        <_>
          31 5 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 6 3 -1.0</_>
        <_>
          12 1 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 17 3 -1.0</_>
        <_>
          3 1 17 1 3.0</_></rects>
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
          14 2 9 10 -1.0</_>
        <_>
          17 2 3 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 6 3 -1.0</_>
        <_>
          14 12 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 4 9 5 -1.0</_>
        <_>
          37 4 3 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 4 12 8 -1.0</_>
        <_>
          37 4 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 9 4 -1.0</_>
        <_>
          19 7 3 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 32 3 -1.0</_>
        <_>
          13 6 32 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 38 2 -1.0</_>
        <_>
          8 1 19 1 2.0</_>
        <_>
          27 2 19 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 3 16 8 -1.0</_>
        <_>
          34 3 8 8 2.0</_></rects>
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
          1 6 18 8 -1.0</_>
        <_>
          1 6 9 4 2.0</_>
        <_>
          10 10 9 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 10 2 -1.0</_>
        <_>
          22 6 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 6 4 4 -1.0</_>
        <_>
          35 8 4 2 2.0</_></rects>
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
          19 1 9 11 -1.0</_>
        <_>
          22 1 3 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 7 3 -1.0</_>
        <_>
          16 1 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 30 2 -1.0</_>
        <_>
          15 0 15 1 2.0</_>
        <_>
          30 1 15 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 24 2 -1.0</_>
        <_>
          13 11 12 1 2.0</_>
        <_>
          25 12 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 28 2 -1.0</_>
        <_>
          11 1 14 1 2.0</_>
        <_>
          25 2 14 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 12 10 -1.0</_>
        <_>
          20 0 4 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 0 9 14 -1.0</_>
        <_>
          33 0 3 14 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 5 6 5 -1.0</_>
        <_>
          34 5 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 9 9 -1.0</_>
        <_>
          20 0 3 9 3.0</_></rects>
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
          2 6 16 1 -1.0</_>
        <_>
          10 6 8 1 2.0</_></rects>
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
          34 6 7 2 -1.0</_>
        <_>
          34 7 7 1 2.0</_></rects>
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
          36 6 6 4 -1.0</_>
        <_>
          38 6 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 12 4 -1.0</_>
        <_>
          18 3 4 4 3.0</_></rects>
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
          14 4 12 6 -1.0</_>
        <_>
          18 4 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 1 9 12 -1.0</_>
        <_>
          31 1 3 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 10 5 3 -1.0</_>
        <_>
          23 11 5 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 11 3 -1.0</_>
        <_>
          13 11 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 7 6 3 -1.0</_>
        <_>
          32 7 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 9 10 -1.0</_>
        <_>
          21 1 3 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 6 3 -1.0</_>
        <_>
          17 3 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 7 14 1 -1.0</_>
        <_>
          32 7 7 1 2.0</_></rects>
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
          33 4 6 5 -1.0</_>
        <_>
          35 4 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 11 1 2 -1.0</_>
        <_>
          20 12 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 33 3 -1.0</_>
        <_>
          21 10 11 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 24 1 -1.0</_>
        <_>
          14 6 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 4 2 6 -1.0</_>
        <_>
          36 6 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 18 6 -1.0</_>
        <_>
          7 2 18 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 9 9 -1.0</_>
        <_>
          18 3 3 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 16 3 -1.0</_>
        <_>
          7 2 16 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 2 12 9 -1.0</_>
        <_>
          38 2 4 9 3.0</_></rects>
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
          12 7 15 2 -1.0</_>
        <_>
          17 7 5 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 40 2 -1.0</_>
        <_>
          8 11 20 1 2.0</_>
        <_>
          28 12 20 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 5 6 5 -1.0</_>
        <_>
          37 5 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 5 12 6 -1.0</_>
        <_>
          36 5 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 3 9 6 -1.0</_>
        <_>
          31 3 3 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 24 2 -1.0</_>
        <_>
          0 9 12 1 2.0</_>
        <_>
          12 10 12 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 8 11 -1.0</_>
        <_>
          20 1 4 11 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 12 11 -1.0</_>
        <_>
          15 0 4 11 3.0</_></rects>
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
          17 3 8 6 -1.0</_>
        <_>
          17 5 8 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 20 3 -1.0</_>
        <_>
          7 2 20 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 13 3 -1.0</_>
        <_>
          14 12 13 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          41 2 6 9 -1.0</_>
        <_>
          41 5 6 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 12 8 -1.0</_>
        <_>
          7 3 6 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 0 15 12 -1.0</_>
        <_>
          38 0 5 12 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 15 3 -1.0</_>
        <_>
          4 1 15 1 3.0</_></rects>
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
          28 0 15 11 -1.0</_>
        <_>
          33 0 5 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 3 12 7 -1.0</_>
        <_>
          41 3 6 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 4 8 5 -1.0</_>
        <_>
          25 4 4 5 2.0</_></rects>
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
          5 11 16 3 -1.0</_>
        <_>
          5 12 16 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 13 3 -1.0</_>
        <_>
          4 12 13 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 14 3 -1.0</_>
        <_>
          17 7 14 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 2 10 -1.0</_>
        <_>
          7 2 1 10 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 4 4 4 -1.0</_>
        <_>
          34 6 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 4 12 -1.0</_>
        <_>
          14 6 4 4 3.0</_></rects>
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
          11 10 4 3 -1.0</_>
        <_>
          11 11 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 9 8 -1.0</_>
        <_>
          19 4 3 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 1 18 2 -1.0</_>
        <_>
          22 1 9 1 2.0</_>
        <_>
          31 2 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 43 9 -1.0</_>
        <_>
          0 6 43 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 9 4 3 -1.0</_>
        <_>
          23 10 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 9 5 -1.0</_>
        <_>
          19 5 3 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 10 2 2 -1.0</_>
        <_>
          23 11 2 1 2.0</_></rects>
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
          40 1 8 9 -1.0</_>
        <_>
          44 1 4 9 2.0</_></rects>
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
          35 3 6 6 -1.0</_>
        <_>
          37 3 2 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 1 12 12 -1.0</_>
        <_>
          33 1 6 12 2.0</_></rects>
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
          16 10 22 4 -1.0</_>
        <_>
          16 12 22 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 9 6 -1.0</_>
        <_>
          15 7 3 6 3.0</_></rects>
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
          1 4 9 5 -1.0</_>
        <_>
          4 4 3 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 6 7 -1.0</_>
        <_>
          5 4 2 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 4 5 -1.0</_>
        <_>
          19 5 2 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 5 21 7 -1.0</_>
        <_>
          31 5 7 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 3 9 10 -1.0</_>
        <_>
          34 3 3 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 12 4 -1.0</_>
        <_>
          7 2 6 2 2.0</_>
        <_>
          13 4 6 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 3 -1.0</_>
        <_>
          14 2 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 9 3 -1.0</_>
        <_>
          17 6 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 1 1 12 -1.0</_>
        <_>
          20 5 1 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 2 9 8 -1.0</_>
        <_>
          37 2 3 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 3 9 5 -1.0</_>
        <_>
          36 3 3 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 14 2 -1.0</_>
        <_>
          22 0 7 1 2.0</_>
        <_>
          29 1 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 45 8 -1.0</_>
        <_>
          16 3 15 8 3.0</_></rects>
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
          36 5 6 3 -1.0</_>
        <_>
          38 5 2 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 8 10 -1.0</_>
        <_>
          16 4 4 5 2.0</_>
        <_>
          20 9 4 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 9 8 -1.0</_>
        <_>
          16 0 3 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          26 8 6 6 -1.0</_>
        <_>
          26 10 6 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 5 5 4 -1.0</_>
        <_>
          37 7 5 2 2.0</_></rects>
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
          33 5 7 2 -1.0</_>
        <_>
          33 6 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 2 12 12 -1.0</_>
        <_>
          36 2 4 12 3.0</_></rects>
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
          10 0 12 3 -1.0</_>
        <_>
          10 1 12 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 6 2 -1.0</_>
        <_>
          21 10 6 1 2.0</_></rects>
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
          15 8 9 3 -1.0</_>
        <_>
          18 8 3 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 25 3 -1.0</_>
        <_>
          14 6 25 1 3.0</_></rects>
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
          9 10 26 2 -1.0</_>
        <_>
          9 10 13 1 2.0</_>
        <_>
          22 11 13 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 7 6 7 -1.0</_>
        <_>
          25 7 3 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 10 6 3 -1.0</_>
        <_>
          30 11 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 45 1 -1.0</_>
        <_>
          18 5 15 1 3.0</_></rects>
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
          20 5 8 4 -1.0</_>
        <_>
          24 5 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 8 3 -1.0</_>
        <_>
          19 1 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 3 9 9 -1.0</_>
        <_>
          38 6 9 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 46 3 -1.0</_>
        <_>
          23 11 23 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 14 4 -1.0</_>
        <_>
          18 12 14 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 9 4 -1.0</_>
        <_>
          3 5 3 4 3.0</_></rects>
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
          32 7 8 2 -1.0</_>
        <_>
          32 8 8 1 2.0</_></rects>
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
          32 2 15 10 -1.0</_>
        <_>
          37 2 5 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          37 4 6 7 -1.0</_>
        <_>
          39 4 2 7 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 22 6 -1.0</_>
        <_>
          0 0 11 3 2.0</_>
        <_>
          11 3 11 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          29 8 9 4 -1.0</_>
        <_>
          32 8 3 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 12 5 -1.0</_>
        <_>
          16 7 4 5 3.0</_></rects>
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
          30 4 14 10 -1.0</_>
        <_>
          37 4 7 10 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 6 18 3 -1.0</_>
        <_>
          23 7 18 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 20 2 -1.0</_>
        <_>
          18 10 10 1 2.0</_>
        <_>
          28 11 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 2 24 9 -1.0</_>
        <_>
          32 2 8 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 8 4 -1.0</_>
        <_>
          17 5 4 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 30 1 -1.0</_>
        <_>
          28 13 15 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 16 1 -1.0</_>
        <_>
          21 1 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          40 0 8 12 -1.0</_>
        <_>
          40 4 8 4 3.0</_></rects>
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
          35 6 8 2 -1.0</_>
        <_>
          35 7 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 5 2 -1.0</_>
        <_>
          21 2 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          42 3 6 3 -1.0</_>
        <_>
          45 3 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 14 2 -1.0</_>
        <_>
          15 11 7 1 2.0</_>
        <_>
          22 12 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 5 3 -1.0</_>
        <_>
          14 2 5 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 13 3 -1.0</_>
        <_>
          17 6 13 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 22 6 -1.0</_>
        <_>
          30 3 11 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 6 8 -1.0</_>
        <_>
          6 3 3 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 21 1 -1.0</_>
        <_>
          16 7 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          39 1 8 12 -1.0</_>
        <_>
          43 1 4 12 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 10 4 4 -1.0</_>
        <_>
          24 12 4 2 2.0</_></rects>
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
          18 5 22 3 -1.0</_>
        <_>
          18 6 22 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 12 4 -1.0</_>
        <_>
          5 5 4 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 12 5 -1.0</_>
        <_>
          22 5 6 5 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 4 12 10 -1.0</_>
        <_>
          36 4 4 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 4 6 10 -1.0</_>
        <_>
          37 4 2 10 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 34 6 -1.0</_>
        <_>
          29 4 17 6 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 5 3 -1.0</_>
        <_>
          21 10 5 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 2 1 9 -1.0</_>
        <_>
          35 5 1 3 3.0</_></rects>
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
          13 3 9 11 -1.0</_>
        <_>
          16 3 3 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 3 6 11 -1.0</_>
        <_>
          40 3 2 11 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 3 8 6 -1.0</_>
        <_>
          39 3 4 6 2.0</_></rects>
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
          27 6 9 4 -1.0</_>
        <_>
          30 6 3 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 20 2 -1.0</_>
        <_>
          12 12 10 1 2.0</_>
        <_>
          22 13 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 12 11 -1.0</_>
        <_>
          16 3 4 11 3.0</_></rects>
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
          21 13 21 1 -1.0</_>
        <_>
          28 13 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 9 16 3 -1.0</_>
        <_>
          24 10 16 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 6 7 4 -1.0</_>
        <_>
          36 8 7 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 21 1 -1.0</_>
        <_>
          9 7 7 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 25 6 -1.0</_>
        <_>
          6 2 25 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          41 3 6 1 -1.0</_>
        <_>
          44 3 3 1 2.0</_></rects>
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
          8 7 3 6 -1.0</_>
        <_>
          8 9 3 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          28 5 16 4 -1.0</_>
        <_>
          28 5 8 2 2.0</_>
        <_>
          36 7 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 13 -1.0</_>
        <_>
          9 0 1 13 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 15 4 -1.0</_>
        <_>
          19 4 5 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 0 18 1 -1.0</_>
        <_>
          31 0 6 1 3.0</_></rects>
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
          10 2 22 2 -1.0</_>
        <_>
          10 2 11 1 2.0</_>
        <_>
          21 3 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          33 5 9 6 -1.0</_>
        <_>
          33 7 9 2 3.0</_></rects>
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
          4 3 12 2 -1.0</_>
        <_>
          4 3 6 1 2.0</_>
        <_>
          10 4 6 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 12 8 -1.0</_>
        <_>
          21 4 4 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 5 6 4 -1.0</_>
        <_>
          37 5 2 4 3.0</_></rects>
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
          5 10 21 4 -1.0</_>
        <_>
          12 10 7 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 3 6 6 -1.0</_>
        <_>
          34 3 2 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 3 5 -1.0</_>
        <_>
          7 5 1 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 7 10 2 -1.0</_>
        <_>
          43 7 5 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          32 3 16 9 -1.0</_>
        <_>
          40 3 8 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 3 21 9 -1.0</_>
        <_>
          30 3 7 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 14 2 -1.0</_>
        <_>
          14 1 7 1 2.0</_>
        <_>
          21 2 7 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 38 8 -1.0</_>
        <_>
          1 2 19 4 2.0</_>
        <_>
          20 6 19 4 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 6 7 -1.0</_>
        <_>
          15 4 2 7 3.0</_></rects>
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
          1 7 24 1 -1.0</_>
        <_>
          9 7 8 1 3.0</_></rects>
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
          16 0 30 4 -1.0</_>
        <_>
          16 0 15 2 2.0</_>
        <_>
          31 2 15 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 6 12 6 -1.0</_>
        <_>
          40 6 4 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 2 9 9 -1.0</_>
        <_>
          41 2 3 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          30 10 8 4 -1.0</_>
        <_>
          30 12 8 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          27 0 18 1 -1.0</_>
        <_>
          33 0 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 6 9 -1.0</_>
        <_>
          6 4 2 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 6 6 -1.0</_>
        <_>
          3 4 2 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 13 3 -1.0</_>
        <_>
          13 5 13 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 12 22 2 -1.0</_>
        <_>
          19 12 11 1 2.0</_>
        <_>
          30 13 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 1 2 -1.0</_>
        <_>
          11 11 1 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 24 7 -1.0</_>
        <_>
          28 4 12 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 7 16 1 -1.0</_>
        <_>
          28 7 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 8 3 -1.0</_>
        <_>
          10 3 8 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 20 2 -1.0</_>
        <_>
          11 6 10 1 2.0</_>
        <_>
          21 7 10 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 11 3 -1.0</_>
        <_>
          5 10 11 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 12 3 -1.0</_>
        <_>
          14 7 12 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 0 18 2 -1.0</_>
        <_>
          25 0 9 1 2.0</_>
        <_>
          34 1 9 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 4 3 -1.0</_>
        <_>
          11 3 4 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 5 9 6 -1.0</_>
        <_>
          39 5 3 6 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 6 3 3 -1.0</_>
        <_>
          38 7 3 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          31 3 10 9 -1.0</_>
        <_>
          31 6 10 3 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 18 6 -1.0</_>
        <_>
          12 8 9 3 2.0</_>
        <_>
          21 11 9 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 12 9 -1.0</_>
        <_>
          12 5 4 9 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 6 8 -1.0</_>
        <_>
          7 2 2 8 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 6 2 -1.0</_>
        <_>
          5 5 2 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 3 14 2 -1.0</_>
        <_>
          30 3 7 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 10 3 -1.0</_>
        <_>
          23 5 5 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 35 4 -1.0</_>
        <_>
          4 2 35 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          41 2 6 11 -1.0</_>
        <_>
          44 2 3 11 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 3 3 -1.0</_>
        <_>
          5 5 1 3 3.0</_></rects>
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
          40 3 6 5 -1.0</_>
        <_>
          42 3 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 4 -1.0</_>
        <_>
          2 6 2 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          42 0 3 6 -1.0</_>
        <_>
          42 3 3 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 4 6 -1.0</_>
        <_>
          19 7 4 2 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          25 13 18 1 -1.0</_>
        <_>
          31 13 6 1 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 28 3 -1.0</_>
        <_>
          27 6 14 3 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 28 2 -1.0</_>
        <_>
          6 3 28 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 22 2 -1.0</_>
        <_>
          18 0 11 1 2.0</_>
        <_>
          29 1 11 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 34 2 -1.0</_>
        <_>
          0 4 17 1 2.0</_>
        <_>
          17 5 17 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 16 2 -1.0</_>
        <_>
          12 12 8 1 2.0</_>
        <_>
          20 13 8 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 2 6 5 -1.0</_>
        <_>
          40 2 2 5 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 5 5 2 -1.0</_>
        <_>
          38 6 5 1 2.0</_></rects>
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
          35 7 5 2 -1.0</_>
        <_>
          35 8 5 1 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          35 6 1 4 -1.0</_>
        <_>
          35 8 1 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 8 8 -1.0</_>
        <_>
          15 6 4 8 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 12 4 -1.0</_>
        <_>
          16 7 4 4 3.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          38 5 4 4 -1.0</_>
        <_>
          38 7 4 2 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          36 1 12 7 -1.0</_>
        <_>
          42 1 6 7 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          34 4 12 9 -1.0</_>
        <_>
          40 4 6 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 9 -1.0</_>
        <_>
          8 0 1 9 2.0</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 42 2 -1.0</_>
        <_>
          5 11 21 1 2.0</_>
        <_>
          26 12 21 1 2.0</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
